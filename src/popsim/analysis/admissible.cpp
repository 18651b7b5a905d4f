// The largest admissible revision scale: the protocol's switch probabilities out of every
// strategy must sum to at most 1 on all of X_ext (paper eq. 8). For every protocol but logit the
// probabilities are rho times a scale-free function r_ij(x), so rho_max = 1 / sup max_i
// sum_j r_ij(x). Where the supremum sits at a vertex of X_ext it is computed exactly there;
// otherwise it is the maximum over a deterministic lattice sample of X_ext followed by a local
// pattern search from the best sampled states (an estimate from below of the supremum).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include "popsim/analysis/admissible.hpp"
#include "popsim/core/error.hpp"
#include "sampling.hpp"

namespace popsim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Largest row sum of the protocol at scale 1 with the in-game shares x facing payoffs p, in
// O(n) rather than by forming the n x n matrix (the vertex scans were O(n^3), seconds for
// n = 1000): each protocol's unit_row_sum knows which row is largest.
double max_row_sum(const Protocol& protocol, const Vector& shares, const Vector& p) {
  if (!p.allFinite())
    throw RuntimeFailure("the payoff map is not finite on X_ext (admissible scale analysis)");
  Index low = 0;
  p.minCoeff(&low);
  return std::visit(
      [&](const auto& m) {
        if constexpr (std::decay_t<decltype(m)>::kAlwaysAdmissible)
          return 0.0;
        else
          return m.unit_row_sum(shares, p, low);
      },
      protocol.model());
}

// The worst state the agents of x can face: F at x itself (when anybody is in the game) and,
// for the shares x / s, the limit s -> 0 where the payoffs tend to F(0).
double worst_at(const Game& game, const Protocol& protocol, const Vector& x, const Vector& p0) {
  const double s = x.sum();
  if (s <= 0.0) return 0.0;
  return std::max(max_row_sum(protocol, x, game.payoff(x)), max_row_sum(protocol, x, p0));
}

// max |F| over the vertices of X_ext: the size of the payoffs.
double payoff_size(const Game& game) {
  double size = 0.0;
  for (const Vector& x : detail::extended_vertices(game.size()))
    size = std::max(size, game.payoff(x).cwiseAbs().maxCoeff());
  return size;
}

// Where the protocol says so (Smith: its row sums are convex in p and increasing in every gain),
// the largest row sum peaks at a vertex of X_ext when F is linear (convex in x) and for
// congestion games with beta >= 0 (p_j depends on x_j alone and decreases in it, so x = e_i makes
// p_i smallest and every other p_j largest at once).
bool vertices_are_exact(const Game& game, const Protocol& protocol) {
  const bool at_vertices =
      std::visit([](const auto& m) { return m.kWorstAtVertices; }, protocol.model());
  if (!at_vertices) return false;
  if (game.is_linear()) return true;
  const auto* congestion = std::get_if<CongestionGame>(&game.model());
  return congestion != nullptr && (congestion->beta.array() >= 0.0).all() &&
         congestion->exponent > 0.0;
}

double max_over_vertices(const Game& game, const Protocol& protocol) {
  double worst = 0.0;
  for (const Vector& x : detail::extended_vertices(game.size()))
    worst = std::max(worst, max_row_sum(protocol, x, game.payoff(x)));
  return worst;
}

// Moves of the pattern search: +-h along every e_i and along every e_i - e_j, kept in X_ext.
bool best_move(const Game& game, const Protocol& protocol, const Vector& p0, double h, Vector& x,
               double& value) {
  const Index n = x.size();
  Vector best = x;
  double best_value = value;
  const auto consider = [&](const Vector& y) {
    if ((y.array() < 0.0).any() || y.sum() > 1.0) return;
    const double v = worst_at(game, protocol, y, p0);
    if (v > best_value) {
      best_value = v;
      best = y;
    }
  };
  for (Index i = 0; i < n; ++i) {
    consider(x + h * Vector::Unit(n, i));
    consider(x - h * Vector::Unit(n, i));
    for (Index j = 0; j < n; ++j)
      if (j != i) consider(x + h * (Vector::Unit(n, i) - Vector::Unit(n, j)));
  }
  if (best_value <= value) return false;
  x = best;
  value = best_value;
  return true;
}

double refine(const Game& game, const Protocol& protocol, const Vector& p0, Vector x,
              double value) {
  double h = 0.05;
  for (int iteration = 0; iteration < 400 && h > 1e-10; ++iteration)
    if (!best_move(game, protocol, p0, h, x, value)) h *= 0.5;
  return value;
}

// The sample: the lattice of X_ext (sampling.hpp) within about 10^8 flops, then a
// pattern search from the 4 best states when n <= 12 (its moves cost O(n^4) per step).
double max_over_sample(const Game& game, const Protocol& protocol) {
  const Index n = game.size();
  const double square = static_cast<double>(n) * static_cast<double>(n);
  const auto budget = static_cast<std::size_t>(std::clamp(1e8 / square, 3.0, 20000.0));
  const Vector p0 = game.payoff(Vector::Zero(n));
  std::vector<std::pair<double, Vector>> scored;
  for (const Vector& x : detail::extended_state_sample(n, budget))
    scored.emplace_back(worst_at(game, protocol, x, p0), x);
  const auto by_value = [](const auto& a, const auto& b) { return a.first > b.first; };
  std::stable_sort(scored.begin(), scored.end(), by_value);
  // The vertices through worst_at as well: at x = 0 nobody is in the game and only the limits
  // s -> 0 count (bnn's and pairwise's values at s = 0 itself are conventions).
  double worst = scored.front().first;
  for (const Vector& x : detail::extended_vertices(n))
    worst = std::max(worst, worst_at(game, protocol, x, p0));
  if (n > 12) return worst;
  for (std::size_t k = 0; k < std::min<std::size_t>(4, scored.size()); ++k)
    worst = std::max(worst, refine(game, protocol, p0, scored[k].second, scored[k].first));
  return worst;
}

}  // namespace

bool scale_is_admissible(double scale, double rho_max) {
  return scale <= rho_max * (1.0 + 1e-12);
}

AdmissibleScale admissible_scale(const Game& game, const Protocol& protocol) {
  // Logit probabilities are a distribution over all strategies for every eta.
  if (protocol.always_admissible() || game.size() == 0) return {kInfinity, true};
  AdmissibleScale result;
  result.exact = vertices_are_exact(game, protocol);
  const double worst =
      result.exact ? max_over_vertices(game, protocol) : max_over_sample(game, protocol);
  // Row sums are payoff differences: below 1e-12 of the payoffs' size they are rounding (bnn's
  // average payoff of equal payoffs is not always exactly that payoff), not a bound on rho.
  result.value = worst > 1e-12 * payoff_size(game) ? 1.0 / worst : kInfinity;
  return result;
}

double largest_admissible_scale(const Game& game, const Protocol& protocol) {
  return admissible_scale(game, protocol).value;
}

namespace {

// Population q's largest row sum at the flat state x: at x itself and, for its shares, in the
// limit where its own agents leave the game (its payoffs then tend to F with its block at 0).
double worst_of_population(const Game& game, const Protocol& protocol, const Block& b,
                           const Vector& x) {
  const Vector shares = x.segment(b.offset, b.size);
  if (shares.sum() <= 0.0) return 0.0;
  Vector without = x;
  without.segment(b.offset, b.size).setZero();
  return std::max(max_row_sum(protocol, shares, game.payoff(x).segment(b.offset, b.size)),
                  max_row_sum(protocol, shares, game.payoff(without).segment(b.offset, b.size)));
}

// Each population's vertices 0, m_q e_i (or its lattice sample), combined.
std::vector<Vector> population_states(const Layout& layout, const std::vector<double>& masses,
                                      bool vertices_only, std::size_t budget) {
  std::vector<std::vector<Vector>> factors;
  const auto per_population = static_cast<std::size_t>(
      std::max(3.0, std::pow(static_cast<double>(budget), 1.0 / layout.populations())));
  for (int q = 0; q < layout.populations(); ++q) {
    const Index n = layout.block(q).size;
    factors.push_back(vertices_only ? detail::extended_vertices(n)
                                    : detail::extended_state_sample(n, per_population));
  }
  return detail::product_states(factors, masses, budget);
}

}  // namespace

AdmissibleScale admissible_scale(const Game& game, const Protocol& protocol, const Layout& layout,
                                 const std::vector<double>& masses, int population) {
  if (layout.populations() == 1) return admissible_scale(game, protocol);
  if (protocol.always_admissible()) return {kInfinity, true};
  // The product of the populations' vertices holds the maximum where it does for one
  // population; enumerated up to this many states, sampled beyond.
  constexpr std::size_t kVertexBudget = 200000;
  constexpr std::size_t kSampleBudget = 20000;
  double vertices = 1.0;
  for (int q = 0; q < layout.populations(); ++q)
    vertices *= static_cast<double>(layout.block(q).size + 1);
  AdmissibleScale result;
  result.exact = vertices_are_exact(game, protocol) && vertices <= kVertexBudget;
  std::vector<Vector> states = population_states(layout, masses, true, kVertexBudget);
  if (!result.exact) {
    std::vector<Vector> sample = population_states(layout, masses, false, kSampleBudget);
    states.insert(states.end(), sample.begin(), sample.end());
  }
  const Block& b = layout.block(population);
  double worst = 0.0, size = 0.0;
  for (const Vector& x : states) {
    worst = std::max(worst, worst_of_population(game, protocol, b, x));
    size = std::max(size, game.payoff(x).cwiseAbs().maxCoeff());
  }
  result.value = worst > 1e-12 * size ? 1.0 / worst : kInfinity;
  return result;
}

}  // namespace popsim
