#include "popsim/analysis/problem_check.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "popsim/analysis/admissible.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"

namespace popsim {
namespace {

void check_admissible(const Problem& problem, Violations& out) {
  const Protocol& protocol = problem.protocol;
  if (protocol.always_admissible()) return;
  const double scale = protocol.scale();
  const double scale_max = largest_admissible_scale(problem.game, protocol);
  if (!scale_is_admissible(scale, scale_max))
    out.push_back({std::string("protocol.") + protocol.scale_key(),
                   fmt::format("{} is not admissible: some switch probabilities would sum to more "
                               "than 1 somewhere on the extended state space; the largest "
                               "admissible value is {}",
                               scale, scale_max)});
}

void check_rate_against_game(const Problem& problem, Violations& out) {
  const RateSpec& rate = problem.rate;
  const std::string_view policy =
      std::visit([](const auto& s) -> std::string_view { return s.kName; }, rate);
  const bool paper = std::holds_alternative<Algorithm1Spec>(rate);
  const bool measured = std::holds_alternative<MeasuredAlgorithm1Spec>(rate);
  if ((paper || measured) && !problem.protocol.is_smith()) {
    out.push_back({"rate.policy", fmt::format("{} needs protocol.kind = \"smith\" (its storage "
                                              "function is Smith's)",
                                              policy)});
    return;
  }
  if (paper && !std::get<Algorithm1Spec>(rate).M) {
    const double M = algorithm1_M(problem.strategies(), problem.protocol.scale(),
                                  jacobian_bound(problem.game), problem.delays);
    if (!std::isfinite(M))
      out.push_back(
          {"rate.M",
           "the paper's constant M overflows for this game, rho and delays; give rate.M"});
  }
  if (problem.delays.max() > 0.0) return;
  if (measured && !std::get<MeasuredAlgorithm1Spec>(rate).window)
    out.push_back({"rate.window", "is required when no delay is positive (its default is d_max)"});
  const auto* step_down = std::get_if<StepDownSpec>(&rate);
  const auto* transit = std::get_if<TransitTargetSpec>(&rate);
  if ((step_down && !step_down->period) || (transit && !transit->period))
    out.push_back({"rate.period",
                   "is required when no delay is positive (its default is a multiple of d_max)"});
}

}  // namespace

void check_problem(const Problem& problem, Violations& out) {
  const std::size_t before = out.size();
  check_problem_structure(problem, out);
  if (out.size() != before) return;  // the analysis needs a well-formed problem
  check_admissible(problem, out);
  check_rate_against_game(problem, out);
}

}  // namespace popsim
