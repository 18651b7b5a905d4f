// Contractivity (paper Definition 1, in the differential form of eq. 4): z^T DF(x) z <= 0 for
// every x and every tangent direction z (sum z = 0). The number reported is the largest
// eigenvalue of the symmetric part of DF compressed to the tangent space.
#include <algorithm>
#include <cmath>
#include <limits>

#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/analysis/contractivity.hpp"
#include "popsim/core/error.hpp"
#include "sampling.hpp"

namespace popsim {
namespace {

constexpr double kContractiveTolerance = 1e-12;

// An orthonormal basis of {z : sum z = 0} (the Helmert basis): column k - 1 is
// (1, ..., 1, -k, 0, ..., 0) / sqrt(k (k + 1)) with k ones. Compressing with it avoids the
// spurious zero eigenvalue that P S P (P = I - 11^T / n) has along 1.
Matrix tangent_basis(Index n) {
  Matrix Q = Matrix::Zero(n, std::max<Index>(n - 1, 0));
  for (Index k = 1; k < n; ++k) {
    const double norm = std::sqrt(static_cast<double>(k) * static_cast<double>(k + 1));
    Q.col(k - 1).head(k).setConstant(1.0 / norm);
    Q(k, k - 1) = -static_cast<double>(k) / norm;
  }
  return Q;
}

double largest_tangent_eigenvalue(const Matrix& jacobian, const Matrix& Q) {
  if (!jacobian.allFinite())
    throw RuntimeFailure("DF is not finite somewhere on X_ext (contractivity analysis)");
  const Matrix symmetric = 0.5 * (jacobian + jacobian.transpose());
  const Matrix compressed = Q.transpose() * symmetric * Q;
  Eigen::SelfAdjointEigenSolver<Matrix> solver(compressed, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();  // ascending; maxCoeff is robust to NaN ordering
}

// DF is the same at every state: linear games, and congestion games with exponent 1 (nothing
// is known of a callable game's).
bool jacobian_is_constant(const Game& game) {
  if (const auto* congestion = std::get_if<CongestionGame>(&game.model()))
    return congestion->exponent == 1.0;
  return game.is_linear();
}

// Enough states for a fine sample in small dimensions while keeping the total work (one
// (n-1)-dimensional eigenproblem per state) to about 10^8 flops.
std::size_t sample_budget(Index n) {
  const double cube = std::pow(static_cast<double>(n), 3.0);
  return static_cast<std::size_t>(std::clamp(1e8 / cube, 3.0, 5000.0));
}

// The tangent space is {0}: the quadratic form vanishes identically.
Contractivity trivially_contractive() {
  Contractivity result;
  result.contractive = result.exact = true;
  result.sample_size = 1;
  return result;
}

// The largest tangent eigenvalue over the states where DF can differ: one evaluation when DF
// is constant (exact), otherwise the maximum over the states that `sample()` returns (called only
// then). Rounding in the eigenvalue is relative to the size of DF (a zero-sum game with payoffs of
// order 10^6 must still come out contractive).
template <class Sample>
Contractivity tangent_contractivity(const Game& game, const Matrix& Q, Sample&& sample) {
  Contractivity result;
  if (jacobian_is_constant(game)) {
    result.eigenvalue = largest_tangent_eigenvalue(game.jacobian(Vector::Zero(game.size())), Q);
    result.exact = true;
    result.sample_size = 1;
  } else {
    const std::vector<Vector> states = sample();
    result.eigenvalue = -std::numeric_limits<double>::infinity();
    for (const Vector& x : states)
      result.eigenvalue =
          std::max(result.eigenvalue, largest_tangent_eigenvalue(game.jacobian(x), Q));
    result.sample_size = static_cast<Index>(states.size());
  }
  result.contractive =
      result.eigenvalue <= kContractiveTolerance * std::max(1.0, jacobian_bound(game));
  return result;
}

}  // namespace

Contractivity contractivity(const Game& game, const Layout& layout,
                            const std::vector<double>& masses) {
  if (layout.populations() == 1) return contractivity(game);
  // The product of the populations' tangent spaces: one Helmert block per population.
  const Index n = game.size();
  Index columns = 0;
  for (int q = 0; q < layout.populations(); ++q) columns += layout.block(q).size - 1;
  Matrix Q = Matrix::Zero(n, columns);
  for (int q = 0, column = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    Q.block(b.offset, column, b.size, b.size - 1) = tangent_basis(b.size);
    column += static_cast<int>(b.size - 1);
  }
  if (columns == 0) return trivially_contractive();
  return tangent_contractivity(game, Q, [&] {
    std::vector<std::vector<Vector>> factors;
    for (int q = 0; q < layout.populations(); ++q)
      factors.push_back(detail::extended_state_sample(layout.block(q).size, 16));
    return detail::product_states(factors, masses, sample_budget(n));
  });
}

Contractivity contractivity(const Game& game) {
  const Index n = game.size();
  if (n <= 1) return trivially_contractive();
  // Nonlinear maps: the maximum over the lattice sample of X_ext (sampling.hpp), which always
  // contains 0, the vertices (budget permitting) and the barycenter.
  return tangent_contractivity(game, tangent_basis(n),
                               [&] { return detail::extended_state_sample(n, sample_budget(n)); });
}

}  // namespace popsim
