#include "popsim/analysis/quantities.hpp"

#include <fmt/format.h>

#include <limits>

#include "popsim/analysis/nash.hpp"
#include "popsim/model/storage.hpp"

namespace popsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void single_population_row(const Trajectory& path, Index r, const QuantityContext& context,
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

// The summed storage of the populations, each with its protocol's storage_rho.
double total_storage(const Problem& problem, const Game& game, const Vector& x) {
  const Layout layout = problem.layout();
  const Vector p = game.payoff(x);
  double total = 0.0;
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    total += smith_storage(x.segment(b.offset, b.size), p.segment(b.offset, b.size),
                           storage_rho(problem.populations[static_cast<std::size_t>(q)].protocol));
  }
  return total;
}

}  // namespace

PathQuantities::PathQuantities(const Problem& problem)
    : problem_(problem), game_(flat_game(problem)), equilibria_(problem_equilibria(problem)) {}

QuantityContext PathQuantities::context() const {
  return {game_, problem_.populations.front().protocol, equilibria_,
          problem_.population_count() > 1 ? &problem_ : nullptr};
}

std::vector<Vector> problem_equilibria(const Problem& problem) {
  if (problem.population_count() == 1 || problem.coupling == Coupling::kShared)
    return nash_equilibria(problem.game);
  std::vector<double> masses;
  for (const Population& population : problem.populations) masses.push_back(population.mass);
  return multi_population_equilibria(problem.game, problem.layout(), masses).equilibria;
}

Vector measured_state(const Problem& problem, const Vector& x) {
  if (problem.population_count() == 1 || problem.coupling == Coupling::kBlocks) return x;
  const Index n = problem.game.size();
  Vector aggregate = Vector::Zero(n);
  for (int q = 0; q < problem.population_count(); ++q) aggregate += x.segment(q * n, n);
  return aggregate;
}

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

std::vector<std::string> trajectory_quantities(const QuantityContext& context, Index strategies) {
  if (context.problem == nullptr) return trajectory_quantities(strategies);
  const Problem& problem = *context.problem;
  std::vector<std::string> names;
  for (const char* kind : {"x", "y"})
    for (int q = 0; q < problem.population_count(); ++q)
      for (Index i = 1; i <= problem.size_of(q); ++i)
        names.push_back(fmt::format("{}.{}.{}", kind,
                                    problem.populations[static_cast<std::size_t>(q)].name, i));
  for (const Population& population : problem.populations)
    names.push_back(fmt::format("y.{}", population.name));
  names.emplace_back("y");
  for (const Population& population : problem.populations)
    names.push_back(fmt::format("lambda.{}", population.name));
  names.emplace_back("storage");
  names.emplace_back("dist_ne");
  return names;
}

double distance_to_nearest(const Vector& x, const std::vector<Vector>& equilibria) {
  double best = kNaN;
  for (const Vector& z : equilibria) {
    const double d = (x - z).norm();
    if (!(d >= best)) best = d;  // also replaces the initial NaN
  }
  return best;
}

void trajectory_quantities_row(const Trajectory& path, Index r, const QuantityContext& context,
                               double* out) {
  if (context.problem == nullptr) return single_population_row(path, r, context, out);
  const Problem& problem = *context.problem;
  const Layout layout = problem.layout();
  const Index n = path.strategies();
  const int P = layout.populations();
  const Vector x = path.x(r);
  const Vector y = path.y(r);
  double* at = out;
  for (Index i = 0; i < n; ++i) *at++ = x[i];
  for (Index i = 0; i < n; ++i) *at++ = y[i];
  for (int q = 0; q < P; ++q) *at++ = y.segment(layout.block(q).offset, layout.block(q).size).sum();
  *at++ = y.sum();
  for (int q = 0; q < P; ++q) *at++ = path.lambda(r, q);
  *at++ = total_storage(problem, context.game, x);
  *at++ = distance_to_nearest(measured_state(problem, x), context.nash_equilibria);
}

}  // namespace popsim
