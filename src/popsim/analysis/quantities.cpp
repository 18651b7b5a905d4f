#include "popsim/analysis/quantities.hpp"

#include <fmt/format.h>

#include <limits>

#include "popsim/model/storage.hpp"

namespace popsim {

std::vector<std::string> trajectory_quantities(Index strategies) {
  std::vector<std::string> names;
  for (Index i = 1; i <= strategies; ++i) names.push_back(fmt::format("x{}", i));
  for (Index i = 1; i <= strategies; ++i) names.push_back(fmt::format("y{}", i));
  for (const char* name : {"y", "lambda", "storage", "dist_ne"}) names.emplace_back(name);
  return names;
}

double storage_rho(const Protocol& protocol) {
  const auto* smith = std::get_if<Smith>(&protocol.model());
  return smith != nullptr ? smith->rho : 1.0;
}

double distance_to_nearest(const Vector& x, const std::vector<Vector>& equilibria) {
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const Vector& z : equilibria) {
    const double d = (x - z).norm();
    if (!(d >= best)) best = d;  // also replaces the initial NaN
  }
  return best;
}

void trajectory_quantities_row(const Trajectory& path, Index r, const QuantityContext& context,
                               double* out) {
  const Index n = path.strategies();
  const Vector x = path.x(r);
  const Vector y = path.y(r);
  for (Index i = 0; i < n; ++i) out[i] = x[i];
  for (Index i = 0; i < n; ++i) out[n + i] = y[i];
  out[2 * n] = y.sum();
  out[2 * n + 1] = path.lambda(r);
  out[2 * n + 2] = smith_storage(x, context.game.payoff(x), storage_rho(context.protocol));
  out[2 * n + 3] = distance_to_nearest(x, context.nash_equilibria);
}

}  // namespace popsim
