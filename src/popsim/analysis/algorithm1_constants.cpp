#include "popsim/analysis/algorithm1_constants.hpp"

#include <algorithm>
#include <cmath>

#include "popsim/core/error.hpp"
#include "sampling.hpp"

namespace popsim {
namespace {

// Nothing is known of a callable game's DF: the maximum of its rows' norm over the analysis'
// sample of X_ext, within about 10^8 flops of SVDs (an estimate from below). With several
// populations the sample of all strategies holds every population's states (their masses sum
// to 1).
double sampled_bound(const CallableGame& g, const Block& rows) {
  const double cube = std::pow(static_cast<double>(g.size()), 3.0);
  const auto budget = static_cast<std::size_t>(std::clamp(1e8 / cube, 3.0, 5000.0));
  double bound = 0.0;
  for (const Vector& x : detail::extended_state_sample(g.size(), budget)) {
    const Matrix J = g.jacobian(x).middleRows(rows.offset, rows.size);
    if (!J.allFinite()) throw RuntimeFailure("DF is not finite somewhere on X_ext (the bound B)");
    bound = std::max(bound, Eigen::JacobiSVD<Matrix>(J).singularValues()(0));
  }
  return bound;
}

}  // namespace

double jacobian_bound(const Game& game) {
  struct Bound {
    const Game& game;
    double operator()(const LinearGame& g) const {
      // Largest singular value: ||A||_2 (DF = A everywhere).
      return Eigen::JacobiSVD<Matrix>(g.A).singularValues()(0);
    }
    double operator()(const CongestionGame& g) const {
      // Tasks shared between strategies: the general bound below.
      if (!g.resource.empty()) return jacobian_bound(game, Block{0, g.size()});
      // DF is diagonal with |entries| beta_i e x_i^(e-1), largest at x_i = 1 when e >= 1.
      return (g.beta.cwiseAbs() * g.exponent).maxCoeff();
    }
    double operator()(const CallableGame& g) const { return sampled_bound(g, {0, g.size()}); }
  };
  return std::visit(Bound{game}, game.model());
}

double jacobian_bound(const Game& game, const Block& rows) {
  struct Bound {
    const Block& rows;
    double operator()(const LinearGame& g) const {
      return Eigen::JacobiSVD<Matrix>(g.A.middleRows(rows.offset, rows.size)).singularValues()(0);
    }
    // DF's rows are -beta_i e load^(e - 1) on the columns of the same resource: block diagonal
    // over resources, each block of rank one with norm e load^(e - 1) |beta_r| sqrt(columns),
    // largest at load 1 (e >= 1).
    double operator()(const CongestionGame& g) const {
      double bound = 0.0;
      for (Index r = 0; r < g.size(); ++r) {
        double beta_squares = 0.0, columns = 0.0;
        for (Index k = 0; k < g.size(); ++k) {
          if (g.resource_of(k) != r) continue;
          columns += 1.0;
          if (k >= rows.offset && k < rows.offset + rows.size)
            beta_squares += g.beta[k] * g.beta[k];
        }
        bound = std::max(bound, g.exponent * std::sqrt(beta_squares * columns));
      }
      return bound;
    }
    double operator()(const CallableGame& g) const { return sampled_bound(g, rows); }
  };
  return std::visit(Bound{rows}, game.model());
}

double algorithm1_M(Index n, double rho, double B, const Delays& delays) {
  const double nd = static_cast<double>(n);
  return (1.0 + 2.0 * rho * B * std::sqrt(nd)) * nd * delays.into_totals().norm();
}

namespace {

// See shared_constants: Smith with the largest rho, else the first other protocol (so that a
// policy that needs Smith's storage function says so).
Protocol shared_protocol(const Problem& problem) {
  double rho = 0.0;
  for (const Population& population : problem.populations) {
    const auto* smith = std::get_if<Smith>(&population.protocol.model());
    if (smith == nullptr) return population.protocol;
    rho = std::max(rho, smith->rho);
  }
  return Protocol{Smith{rho}};
}

}  // namespace

GovernedConstants population_constants(const Problem& problem, int population) {
  const Population& p = problem.populations[static_cast<std::size_t>(population)];
  const double B = problem.population_count() == 1 || problem.coupling == Coupling::kShared
                       ? jacobian_bound(problem.game)
                       : jacobian_bound(problem.game, problem.layout().block(population));
  return {problem.size_of(population), p.protocol, p.delays, B};
}

GovernedConstants shared_constants(const Problem& problem) {
  if (problem.coupling == Coupling::kBlocks)
    return {problem.strategies(), shared_protocol(problem), flat_delays(problem),
            jacobian_bound(flat_game(problem))};
  const Index n = problem.game.size();
  Delays longest = Delays::matrix(Matrix::Zero(n, n));
  // Each pair's reach (its delay, or the quantile standing in for a random one).
  for (const Population& population : problem.populations)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i)
        longest.d(j, i) = std::max(longest.d(j, i), population.delays.reach(j, i));
  return {n, shared_protocol(problem), std::move(longest), jacobian_bound(problem.game)};
}

}  // namespace popsim
