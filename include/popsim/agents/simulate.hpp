// One stochastic run of N agents: the exact count-based simulator, the per-agent reference it is
// checked and benchmarked against, and tau-leaping (tau_leap.hpp). The exact and the reference
// simulator have exactly the law of the model for every N; they differ only in cost.
//
// Each agent in the game revises at the jumps of its own Poisson clock of rate lambda(t) and
// switches i -> j with probability rho_ij(p), p = F(c / N) from the in-game counts c; the
// switching agent is out of the game for exactly d_ij and then joins j (at once when d_ij = 0).
// The rate policy observes x = c / N, p = F(x) and the share in transit at every
// k * control_step; the path records the state in force at every k * time.output_step (events at
// that very time included).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "popsim/core/error.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim {

// Which simulator runs the agents (a scenario's agents.method).
enum class AgentMethod { kExact, kTauLeap };
// "exact" or "tau-leap".
std::string_view method_name(AgentMethod method);
// The method called `name`; nullopt when there is none.
std::optional<AgentMethod> method_named(std::string_view name);
// "exact, tau-leap": for messages.
inline constexpr const char* kAgentMethodNames = "exact, tau-leap";

// Which rates a tau leap uses: those at its start (first order in tau), or those at a predicted
// midpoint state (midpoint leaping, second order; agents/detail/tau_leap_engine.hpp).
enum class TauLeapScheme { kFirstOrder, kMidpoint };

// The agent simulators' settings (a scenario's [agents] section).
struct AgentSpec {
  Count N = 100000;
  std::uint64_t seed = 1;  // master seed: replicate r of an ensemble draws from stream(seed, r)
  AgentMethod method = AgentMethod::kExact;
  double tau = 0.002;  // tau-leap step
  TauLeapScheme scheme = TauLeapScheme::kMidpoint;
  double control_step = 0.01;  // how often the rate policy observes the population
};

// One agent simulation to run: the problem and the simulators' settings.
struct AgentRun {
  Problem problem;
  AgentSpec agents;
};

struct SimulationResult {
  Trajectory path;                         // shares of N: x (in game), y_to (in transit to i)
  std::vector<RateUpdate> lambda_updates;  // of the first population, from [0, lambda_0]
  std::vector<std::vector<RateUpdate>> rate_updates;  // of every population
  std::uint64_t events = 0;  // switches + arrivals (tau-leap: agents moved)
  std::uint64_t leaps = 0;   // tau-leap: leaps taken; 0 for the event simulators
  double wall_s = 0.0;       // of the simulation loop alone
  bool interrupted = false;  // stopped by SimulationOptions::stop; path is partial
};

struct SimulationOptions {
  // When this flag, or the process-wide stop request of core/interrupt.hpp (SIGINT, SIGTERM),
  // becomes true, the run stops within a few thousand events and returns what it has with
  // interrupted = true.
  const std::atomic<bool>* stop = nullptr;
};

// The simulator agents.method names. Draws only from `engine` (popsim simulate passes
// stream(seed, 0), replicate r of an ensemble stream(seed, r)). Throws InputError for what
// check_problem_structure and check_agents report, RuntimeFailure when the switch rates stop
// being finite (checked at every output and control time, and every leap).
SimulationResult simulate_agents(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                 const SimulationOptions& options = {});

// The exact simulator: in-game counts and one FIFO of arrival times per ordered pair.
SimulationResult simulate_exact(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                const SimulationOptions& options = {});

// The obvious per-agent implementation: every agent an object, its revision clock or its
// transit end in one binary heap; every revision (also the null ones) is simulated. Slow,
// simple, and the same law: the baseline of the benchmark and of the statistical tests.
SimulationResult simulate_reference(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                    const SimulationOptions& options = {});

// What the agent simulators refuse for this problem, keyed as in scenario files: N outside
// 1..10^12, a control step that is not positive or gives 10^8 control points or more and, for
// tau-leaping (tau_leap.hpp), a tau that does not divide the output and control steps or needs
// too many leaps or transit slots.
void check_agents(const Problem& problem, const AgentSpec& agents, Violations& out);

// check_problem_structure and check_agents, throwing InputError for the first violation: what
// every simulator checks before running (ensembles call it before starting their threads).
void check_agent_inputs(const Problem& problem, const AgentSpec& agents);

// Initial in-game counts by the largest remainder: c_i = floor(N x0_i), then the agents still
// missing go one each to the strategies with the largest fractional parts N x0_i - c_i, equal
// fractional parts in index order. So the counts sum to N exactly, |c_i - N x0_i| < 1, and
// equal shares differ by at most one agent, the earlier strategy getting it: N = 7 of
// (0.7, 0.1, 0.1, 0.1) gives (5, 1, 1, 0).
CountVector initial_counts(const Vector& x0, Count population);

// The agents of each population, N_p = m_p N rounded so that they sum to N (largest remainder,
// ties to the lower index); with one population, N.
std::vector<Count> population_sizes(const Problem& problem, Count population);

// The flat initial counts of all agents: population p's N_p agents by initial_counts of its
// initial shares, block after block. With agents in transit (initial.y) the largest remainder
// runs over x and y together, the 2 n_p shares (x_1, .., x_n, y_1, .., y_n) in that order.
struct InitialCounts {
  CountVector in_game;
  CountVector in_transit;  // to each strategy
};
InitialCounts initial_agent_counts(const Problem& problem, Count population);
// Its in-game part.
CountVector initial_population_counts(const Problem& problem, Count population);

}  // namespace popsim
