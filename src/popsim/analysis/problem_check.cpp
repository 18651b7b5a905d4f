#include "popsim/analysis/problem_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "popsim/analysis/admissible.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"

namespace popsim {
namespace {

void check_admissible(const Problem& problem, const Game& game, int q, Violations& out) {
  const Population& population = problem.populations[static_cast<std::size_t>(q)];
  const Protocol& protocol = population.protocol;
  if (protocol.always_admissible()) return;
  std::vector<double> masses;
  for (const Population& p : problem.populations) masses.push_back(p.mass);
  const double scale = protocol.scale();
  const double scale_max =
      admissible_scale(game, protocol, problem.layout(), masses, q).value;  // inf for logit
  if (!scale_is_admissible(scale, scale_max))
    out.push_back({population_prefix(problem, q) + "protocol." + protocol.scale_key(),
                   fmt::format("{} is not admissible: some switch probabilities would sum to more "
                               "than 1 somewhere on the extended state space; the largest "
                               "admissible value is {}",
                               scale, scale_max)});
}

// Algorithm 1 and the policies whose defaults are multiples of d_max, against the population
// (or populations) they govern: `prefix` names the rate spec's keys.
void check_rate_against_game(const RateSpec& rate, const std::string& prefix,
                             const GovernedConstants& governed, bool all_smith, Violations& out) {
  const Delays& delays = governed.delays;
  const std::string_view policy =
      std::visit([](const auto& s) -> std::string_view { return s.kName; }, rate);
  const bool paper = std::holds_alternative<Algorithm1Spec>(rate);
  const bool measured = std::holds_alternative<MeasuredAlgorithm1Spec>(rate);
  if ((paper || measured) && !all_smith) {
    out.push_back({prefix + ".policy", fmt::format("{} needs protocol.kind = \"smith\" (its "
                                                   "storage function is Smith's)",
                                                   policy)});
    return;
  }
  if (const auto* p = std::get_if<PredictiveSpec>(&rate); p && p->model_rho != 1.0 && !all_smith)
    out.push_back(
        {prefix + ".model_rho", "needs protocol.kind = \"smith\" (it scales Smith's rho)"});
  if (paper && !std::get<Algorithm1Spec>(rate).M) {
    const double M =
        algorithm1_M(governed.strategies, governed.protocol.scale(), governed.B, delays);
    if (!std::isfinite(M))
      out.push_back({prefix + ".M", fmt::format("the paper's constant M overflows for this game, "
                                                "rho and delays; give {}.M",
                                                prefix)});
  }
  if (delays.max() > 0.0) return;
  if (measured && !std::get<MeasuredAlgorithm1Spec>(rate).window)
    out.push_back(
        {prefix + ".window", "is required when no delay is positive (its default is d_max)"});
  const auto* step_down = std::get_if<StepDownSpec>(&rate);
  const auto* transit = std::get_if<TransitTargetSpec>(&rate);
  const auto* predictive = std::get_if<PredictiveSpec>(&rate);
  if (predictive && !predictive->horizon)
    out.push_back({prefix + ".horizon",
                   "is required when no delay is positive (its default is a multiple of d_max)"});
  if ((step_down && !step_down->period) || (transit && !transit->period) ||
      (predictive && !predictive->period))
    out.push_back({prefix + ".period",
                   "is required when no delay is positive (its default is a multiple of d_max)"});
}

}  // namespace

void check_problem(const Problem& problem, Violations& out) {
  const std::size_t before = out.size();
  check_problem_structure(problem, out);
  if (out.size() != before) return;  // the analysis needs a well-formed problem
  const Game game = flat_game(problem);
  for (int q = 0; q < problem.population_count(); ++q) check_admissible(problem, game, q, out);
  for (int q = 0; q < problem.population_count(); ++q) {
    const Population& p = problem.populations[static_cast<std::size_t>(q)];
    if (!std::holds_alternative<PredictiveSpec>(p.rate)) continue;
    if (problem.population_count() > 1)
      out.push_back({population_prefix(problem, q) + "rate.policy",
                     "predictive governs one population only (its model is that population's "
                     "mean field)"});
    // Its predictions continue the mean field from the recorded departures, which only the
    // fixed-delay history can take up (chain stages and quadrature readers start empty).
    if (!p.delays.all_fixed())
      out.push_back({population_prefix(problem, q) + "rate.policy",
                     "predictive needs fixed transit times (delays.law = \"fixed\" for every "
                     "pair)"});
    // Its predictions start from recorded departures; agents on the road at t = 0 have none.
    if (p.y0.size() > 0 && (p.y0.array() > 0.0).any())
      out.push_back({population_prefix(problem, q) + "initial.y",
                     "rate.policy = \"predictive\" cannot start with agents in transit, "
                     "whether they arrive at given times (initial.y_arrival) or not (its "
                     "predictions continue recorded departures, and those on the road at t = 0 "
                     "have none): set initial.y to zeros or choose another policy"});
  }
  if (problem.shared_rate && std::holds_alternative<PredictiveSpec>(*problem.shared_rate)) {
    out.push_back(
        {"rate.policy", "predictive cannot be a shared rate (it governs one population)"});
    return;
  }
  if (problem.shared_rate) {
    bool all_smith = true;
    for (const Population& p : problem.populations) all_smith = all_smith && p.protocol.is_smith();
    check_rate_against_game(*problem.shared_rate, "rate", shared_constants(problem), all_smith,
                            out);
    return;
  }
  for (int q = 0; q < problem.population_count(); ++q) {
    const Population& p = problem.populations[static_cast<std::size_t>(q)];
    check_rate_against_game(p.rate, population_prefix(problem, q) + "rate",
                            population_constants(problem, q), p.protocol.is_smith(), out);
  }
}

}  // namespace popsim
