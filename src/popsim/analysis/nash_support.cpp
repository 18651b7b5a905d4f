// Support enumeration for linear games and the exact solve on a support (also used to polish
// extragradient iterates for any game).
#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "nash_detail.hpp"
#include "popsim/analysis/nash.hpp"

namespace popsim {
namespace detail {
namespace {

constexpr int kNewtonIterations = 30;
constexpr double kResidualTolerance = 1e-13;  // relative to max(1, |p|_inf)

// Residual of F_S(x) = v 1, sum x_S = 1.
Vector support_residual(const Vector& p, const std::vector<Index>& support, const Vector& x,
                        double v) {
  const auto k = static_cast<Index>(support.size());
  Vector r(k + 1);
  double mass = 0.0;
  for (Index a = 0; a < k; ++a) {
    r[a] = p[support[a]] - v;
    mass += x[support[a]];
  }
  r[k] = mass - 1.0;
  return r;
}

// [DF_SS, -1; 1^T, 0], the Jacobian of the residual in (x_S, v).
Matrix support_jacobian(const Matrix& DF, const std::vector<Index>& support) {
  const auto k = static_cast<Index>(support.size());
  Matrix J = Matrix::Zero(k + 1, k + 1);
  for (Index a = 0; a < k; ++a) {
    for (Index b = 0; b < k; ++b) J(a, b) = DF(support[a], support[b]);
    J(a, k) = -1.0;
    J(k, a) = 1.0;
  }
  return J;
}

// Clamps rounding-level negatives to 0 and renormalizes; nothing if x leaves the simplex.
std::optional<Vector> onto_simplex(Vector x) {
  if (!x.allFinite() || x.minCoeff() < -1e-12) return std::nullopt;
  x = x.cwiseMax(0.0);
  const double mass = x.sum();
  if (mass <= 0.0) return std::nullopt;
  return x / mass;
}

}  // namespace

std::optional<Vector> equalize_on_support(const Game& game, const std::vector<Index>& support,
                                          const Vector& start) {
  const auto k = static_cast<Index>(support.size());
  Vector x = Vector::Zero(game.size());
  for (Index i : support) x[i] = start[i];
  Vector p = game.payoff(x);
  double v = 0.0;
  for (Index i : support) v += p[i] / static_cast<double>(k);
  for (int iteration = 0; iteration <= kNewtonIterations; ++iteration) {
    if (!p.allFinite()) return std::nullopt;
    const Vector r = support_residual(p, support, x, v);
    const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
    if (r.cwiseAbs().maxCoeff() <= kResidualTolerance * scale) return onto_simplex(x);
    if (iteration == kNewtonIterations) break;
    const Matrix J = support_jacobian(game.jacobian(x), support);
    const Vector step = Eigen::CompleteOrthogonalDecomposition<Matrix>(J).solve(-r);
    for (Index a = 0; a < k; ++a) x[support[a]] += step[a];
    v += step[k];
    // Payoff maps such as x^exponent are only defined on x >= 0.
    if (!x.allFinite() || x.minCoeff() < -1e-12) return std::nullopt;
    p = game.payoff(x.cwiseMax(0.0));
  }
  return std::nullopt;
}

}  // namespace detail

std::vector<Vector> nash_by_support_enumeration(const LinearGame& linear) {
  const Index n = linear.size();
  if (n > 16) throw std::invalid_argument("support enumeration is limited to 16 strategies");
  const Game game = Game::matrix(linear.A, linear.c);
  std::vector<Vector> equilibria;
  // Supports by increasing size, each size in increasing bit-mask order, so that an
  // equilibrium is recorded with its smallest support (exact zeros off it).
  for (int size = 1; size <= n; ++size) {
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      if (std::popcount(mask) != size) continue;
      std::vector<Index> support;
      for (Index i = 0; i < n; ++i)
        if (mask & (1u << i)) support.push_back(i);
      const Vector barycenter = Vector::Constant(n, 1.0 / static_cast<double>(size));
      const auto x = detail::equalize_on_support(game, support, barycenter);
      if (x && is_nash_equilibrium(game, *x)) detail::add_unique(equilibria, *x);
    }
  }
  detail::sort_equilibria(equilibria);
  return equilibria;
}

}  // namespace popsim
