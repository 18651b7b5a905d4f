// What every agent simulator checks before running, and the initial counts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/parameters.hpp"

namespace popsim {
namespace {

constexpr Count kMaxAgents = 1'000'000'000'000;  // 10^12: counts stay exact in a double
// Enough output rows and control points for any sensible run; more would only exhaust memory
// or time.
constexpr double kMaxGridPoints = 1e8;

}  // namespace

std::string_view method_name(AgentMethod method) {
  return method == AgentMethod::kTauLeap ? "tau-leap" : "exact";
}

std::optional<AgentMethod> method_named(std::string_view name) {
  if (name == "exact") return AgentMethod::kExact;
  if (name == "tau-leap") return AgentMethod::kTauLeap;
  return std::nullopt;
}

void check_agents(const Problem& problem, const AgentSpec& agents, Violations& out) {
  if (agents.N < 1 || agents.N > kMaxAgents)
    out.push_back(
        {"agents.N", fmt::format("must be a whole number in 1..10^12, got {}", agents.N)});
  const std::size_t before = out.size();
  RangeCheck("agents", out).positive("control_step", agents.control_step);
  if (out.size() == before) {
    const double points = problem.time.horizon / agents.control_step;
    if (!(points < kMaxGridPoints))
      out.push_back({"agents.control_step",
                     fmt::format("gives {:.3g} control points to time.horizon; fewer than 10^8 "
                                 "are allowed",
                                 points)});
  }
  if (problem.time.output_step > 0.0 &&
      !(problem.time.horizon / problem.time.output_step < kMaxGridPoints))
    out.push_back(
        {"time.output_step", "gives more than 1e8 points up to time.horizon; use a larger step"});
  if (agents.method == AgentMethod::kTauLeap && out.size() == before)
    check_tau_leap(problem, agents, out);
}

void check_agent_inputs(const Problem& problem, const AgentSpec& agents) {
  Violations problems;
  check_problem_structure(problem, problems);
  if (problems.empty()) check_agents(problem, agents, problems);
  throw_first(problems);
}

CountVector initial_counts(const Vector& x0, Count population) {
  const Index n = x0.size();
  CountVector counts(n);
  const double total = static_cast<double>(population);
  double cumulative = 0.0;
  Count assigned = 0;
  for (Index i = 0; i < n; ++i) {
    cumulative += x0[i];
    const Count up_to = i + 1 == n
                            ? population
                            : static_cast<Count>(std::llround(total * std::min(cumulative, 1.0)));
    counts[i] = std::max<Count>(up_to - assigned, 0);
    assigned += counts[i];
  }
  return counts;
}

std::vector<Count> population_sizes(const Problem& problem, Count population) {
  const std::size_t P = problem.populations.size();
  std::vector<Count> sizes(P);
  std::vector<std::pair<double, std::size_t>> remainders;
  Count assigned = 0;
  for (std::size_t q = 0; q < P; ++q) {
    const double exact = problem.populations[q].mass * static_cast<double>(population);
    sizes[q] = static_cast<Count>(std::floor(exact));
    assigned += sizes[q];
    remainders.emplace_back(exact - std::floor(exact), q);
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; assigned < population && k < P; ++k, ++assigned)
    ++sizes[remainders[k].second];
  return sizes;
}

CountVector initial_population_counts(const Problem& problem, Count population) {
  if (problem.populations.size() == 1)
    return initial_counts(problem.populations.front().x0, population);
  const std::vector<Count> sizes = population_sizes(problem, population);
  const Layout layout = problem.layout();
  CountVector counts(layout.strategies());
  for (int q = 0; q < layout.populations(); ++q)
    counts.segment(layout.block(q).offset, layout.block(q).size) = initial_counts(
        problem.populations[static_cast<std::size_t>(q)].x0, sizes[static_cast<std::size_t>(q)]);
  return counts;
}

}  // namespace popsim
