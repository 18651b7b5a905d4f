// Nash equilibria (paper Definition 2): x on the simplex with (x - z)^T F(x) >= 0 for every z,
// i.e. every strategy in use earns the best payoff. The search strategy per game and the checks
// that every reported equilibrium passes.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "nash_detail.hpp"
#include "popsim/analysis/contractivity.hpp"
#include "popsim/analysis/nash.hpp"

namespace popsim {
namespace {

constexpr Index kSupportEnumerationLimit = 10;  // 2^10 - 1 supports
constexpr double kNashTolerance = 1e-9;
constexpr double kSimplexTolerance = 1e-12;

// Congestion games with beta > 0: each F_i strictly decreases in x_i alone, so F is strictly
// monotone and the equilibrium is unique. Linear games: strictly contractive (negative definite
// on the tangent space) likewise. A callable game's contractivity is only sampled: no proof.
bool equilibrium_is_unique(const Game& game) {
  if (const auto* congestion = std::get_if<CongestionGame>(&game.model()))
    return (congestion->beta.array() > 0.0).all() && congestion->exponent > 0.0;
  return game.is_linear() && contractivity(game).eigenvalue < -1e-12;
}

}  // namespace

double nash_gap(const Game& game, const Vector& x) {
  const Vector p = game.payoff(x);
  return p.maxCoeff() - x.dot(p);
}

bool is_nash_equilibrium(const Game& game, const Vector& x) {
  if (x.size() != game.size() || x.size() == 0 || !x.allFinite()) return false;
  if (x.minCoeff() < -kSimplexTolerance || std::abs(x.sum() - 1.0) > kSimplexTolerance)
    return false;
  const Vector p = game.payoff(x);
  if (!p.allFinite()) return false;
  const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
  return p.maxCoeff() - x.dot(p) <= kNashTolerance * scale;
}

Vector project_to_simplex(const Vector& v) {
  // Duchi et al. (2008): the projection is [v_i - tau]_+ with tau fixed by the largest k such
  // that the k largest entries all stay positive.
  std::vector<double> sorted(v.data(), v.data() + v.size());
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  double running = 0.0;
  double tau = 0.0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    running += sorted[k];
    const double candidate = (running - 1.0) / static_cast<double>(k + 1);
    if (sorted[k] - candidate > 0.0) tau = candidate;
  }
  return (v.array() - tau).cwiseMax(0.0).matrix();
}

NashResult find_nash_equilibria(const Game& game) {
  NashResult result;
  if (const auto* linear = std::get_if<LinearGame>(&game.model());
      linear != nullptr && game.size() <= kSupportEnumerationLimit) {
    result.equilibria = nash_by_support_enumeration(*linear);
    result.exhaustive = true;
    result.method = "support enumeration";
  } else {
    result.equilibria = nash_by_extragradient(game);
    result.exhaustive = !result.equilibria.empty() && equilibrium_is_unique(game);
    result.method = "extragradient";
  }
  for (Vector& x : result.equilibria) x = detail::polished_to_fractions(game, x);
  return result;
}

std::vector<Vector> nash_equilibria(const Game& game) {
  return find_nash_equilibria(game).equilibria;
}

namespace detail {

void add_unique(std::vector<Vector>& equilibria, const Vector& x) {
  for (const Vector& known : equilibria)
    if ((known - x).cwiseAbs().maxCoeff() <= 1e-9) return;
  equilibria.push_back(x);
}

void sort_equilibria(std::vector<Vector>& equilibria) {
  std::sort(equilibria.begin(), equilibria.end(), [](const Vector& a, const Vector& b) {
    return std::lexicographical_compare(b.data(), b.data() + b.size(), a.data(),
                                        a.data() + a.size());
  });
}

}  // namespace detail
}  // namespace popsim
