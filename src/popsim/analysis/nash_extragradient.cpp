// Korpelevich's extragradient method for the Nash variational inequality on the simplex:
//   y = P(x + gamma F(x)),  x <- P(x + gamma F(y)),  gamma = 1 / (2 L), L = B >= Lipschitz(F),
// which converges for contractive (monotone) games. The iterate is then polished by an exact
// solve on its support, so the reported equilibrium is accurate to rounding, not to the
// iteration's stopping tolerance.
#include <algorithm>
#include <cmath>

#include "nash_detail.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/analysis/nash.hpp"

namespace popsim {
namespace {

constexpr double kStopGap = 1e-13;  // relative Nash gap at which the iteration stops

// About 4 * 10^9 flops of payoff evaluations at most (a linear payoff costs 2 n^2).
long iteration_budget(Index n) {
  const double square = static_cast<double>(n) * static_cast<double>(n);
  return static_cast<long>(std::clamp(2e9 / square, 2000.0, 200000.0));
}

Vector extragradient(const Game& game, double gamma) {
  const Index n = game.size();
  Vector x = Vector::Constant(n, 1.0 / static_cast<double>(n));
  Vector p(n);
  const long budget = iteration_budget(n);
  for (long iteration = 0; iteration < budget; ++iteration) {
    game.payoff(x, p);
    if (!p.allFinite()) break;
    if (iteration % 16 == 0) {
      const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
      if (p.maxCoeff() - x.dot(p) <= kStopGap * scale) break;
    }
    const Vector y = project_to_simplex(x + gamma * p);
    game.payoff(y, p);
    x = project_to_simplex(x + gamma * p);
  }
  return x;
}

// Supports to try for the polish: where the iterate is positive, then without entries that are
// small relative to the largest (not yet driven to zero by the iteration).
std::vector<std::vector<Index>> candidate_supports(const Vector& x) {
  std::vector<std::vector<Index>> supports;
  for (double threshold : {0.0, 1e-9, 1e-6}) {
    std::vector<Index> support;
    for (Index i = 0; i < x.size(); ++i)
      if (x[i] > threshold * x.maxCoeff()) support.push_back(i);
    if (supports.empty() || supports.back() != support) supports.push_back(support);
  }
  return supports;
}

}  // namespace

std::vector<Vector> nash_by_extragradient(const Game& game) {
  const double lipschitz = std::max(jacobian_bound(game), 1e-12);
  const Vector x = extragradient(game, 0.5 / lipschitz);
  if (!x.allFinite()) return {};
  for (const auto& support : candidate_supports(x)) {
    const auto polished = detail::equalize_on_support(game, support, x);
    if (polished && is_nash_equilibrium(game, *polished)) return {*polished};
  }
  if (is_nash_equilibrium(game, x)) return {x};
  return {};
}

}  // namespace popsim
