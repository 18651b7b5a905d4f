// What every agent simulator checks before running, and the initial counts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "popsim/agents/detail/time_grid.hpp"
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
    else if (problem.time.output_step > 0.0 &&
             !common_clock(problem.time.output_step, agents.control_step))
      out.push_back(
          {"agents.control_step",
           fmt::format("and time.output_step ({} and {}) must be whole multiples of one step: "
                       "their ratio must be a fraction with a denominator of at most 10^4, so "
                       "that the simulator can tell when an output row and a control tick "
                       "coincide (e.g. 0.1 and 0.3)",
                       agents.control_step, problem.time.output_step)});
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
  const double total = static_cast<double>(population);
  const double mass = x0.sum();
  CountVector counts(n);
  std::vector<double> remainder(static_cast<std::size_t>(n));
  Count assigned = 0;
  for (Index i = 0; i < n; ++i) {
    const double exact = total * (x0[i] / mass);
    counts[i] = std::max<Count>(static_cast<Count>(std::floor(exact)), 0);
    remainder[static_cast<std::size_t>(i)] = exact - static_cast<double>(counts[i]);
    assigned += counts[i];
  }
  // Largest remainders first; equal remainders in index order (stable_sort), so that equal
  // shares get equal treatment whatever their place.
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return remainder[static_cast<std::size_t>(a)] > remainder[static_cast<std::size_t>(b)];
  });
  // Rounding in total * x_i can leave the floors a few agents off N either way; the same order
  // settles that too (from the back when agents must be taken away).
  for (std::size_t k = 0; assigned < population; ++k, ++assigned) ++counts[order[k % order.size()]];
  for (std::size_t k = order.size(); assigned > population;) {
    k = (k == 0 ? order.size() : k) - 1;
    if (counts[order[k]] > 0) {
      --counts[order[k]];
      --assigned;
    }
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

namespace {

// One population's N_p agents over x and y (y empty: all in the game, as initial_counts).
void population_counts(const Population& p, Count size, Index n, CountVector& in_game,
                       CountVector& in_transit) {
  if (p.y0.size() == 0) {
    in_game = initial_counts(p.x0, size);
    in_transit.setZero(n);
    return;
  }
  Vector both(2 * n);
  both << p.x0, p.y0;
  const CountVector counts = initial_counts(both, size);
  in_game = counts.head(n);
  in_transit = counts.tail(n);
}

}  // namespace

InitialCounts initial_agent_counts(const Problem& problem, Count population) {
  InitialCounts out;
  if (problem.populations.size() == 1) {
    const Population& p = problem.populations.front();
    population_counts(p, population, p.x0.size(), out.in_game, out.in_transit);
    return out;
  }
  const std::vector<Count> sizes = population_sizes(problem, population);
  const Layout layout = problem.layout();
  out.in_game.resize(layout.strategies());
  out.in_transit.resize(layout.strategies());
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    CountVector game, transit;
    population_counts(problem.populations[static_cast<std::size_t>(q)],
                      sizes[static_cast<std::size_t>(q)], b.size, game, transit);
    out.in_game.segment(b.offset, b.size) = game;
    out.in_transit.segment(b.offset, b.size) = transit;
  }
  return out;
}

CountVector initial_population_counts(const Problem& problem, Count population) {
  return initial_agent_counts(problem, population).in_game;
}

}  // namespace popsim
