#include "popsim/agents/memory_estimate.hpp"

#include <algorithm>
#include <limits>
#include <type_traits>
#include <variant>

#include "popsim/agents/detail/arrival_queue.hpp"
#include "popsim/agents/detail/delay_queues.hpp"
#include "popsim/agents/detail/random_transit.hpp"
#include "popsim/agents/detail/staged_transit.hpp"
#include "popsim/agents/detail/tau_leap_buckets.hpp"
#include "popsim/agents/detail/time_grid.hpp"
#include "popsim/agents/detail/time_queue.hpp"
#include "popsim/agents/detail/transit_store.hpp"

namespace popsim {
namespace {

// The largest rate a policy can set: its lambda_0 for the policies that only lower it or never
// raise it above lambda_0, a table's largest entry, and no bound for Algorithm 1 (its next rate
// comes from the state).
double largest_rate(const RateSpec& rate) {
  return std::visit(
      [](const auto& spec) {
        using Spec = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<Spec, RateTableSpec>) {
          double largest = 0.0;
          for (const auto& [t, lambda] : spec.table) largest = std::max(largest, lambda);
          return largest;
        } else if constexpr (std::is_same_v<Spec, Algorithm1Spec> ||
                             std::is_same_v<Spec, MeasuredAlgorithm1Spec>) {
          return std::numeric_limits<double>::infinity();
        } else {
          return spec.lambda;
        }
      },
      rate);
}

// The largest share of all agents in transit at once: population p's agents are in transit at
// most lambda_p d_max,p of the time (at most all of them), lambda_p its largest rate, plus those
// on the road at t = 0 (initial.y).
double transit_share_bound(const Problem& problem) {
  double share = 0.0;
  for (const Population& p : problem.populations) {
    const double rate =
        problem.shared_rate ? p.kappa * largest_rate(*problem.shared_rate) : largest_rate(p.rate);
    const double d_max = p.delays.max();
    if (d_max > 0.0) share += p.mass * std::min(1.0, rate * d_max + p.y0.sum());
  }
  return std::min(1.0, share);
}

}  // namespace

SimulationMemory simulation_memory(const Problem& problem, const AgentSpec& agents) {
  SimulationMemory memory;
  const Index n = problem.strategies();
  memory.rows =
      static_cast<Index>(TimeGrid(problem.time.output_step, problem.time.horizon).points());
  // Per row: t, x and y of every strategy, and each population's lambda.
  memory.path = static_cast<double>(memory.rows) *
                static_cast<double>(2 * n + 1 + problem.population_count()) * sizeof(double);
  if (agents.method == AgentMethod::kTauLeap) {
    memory.transit =
        TransitBuckets::slots_needed(flat_delays(problem), agents.tau) * sizeof(double);
    return memory;
  }
  const Delays delays = flat_delays(problem);
  const TransitStore store = transit_store_for(problem, delays);
  if (store == TransitStore::kStages) {  // counts per stage, whatever N
    memory.transit = static_cast<double>(StagedTransit::bytes_for(delays));
    return memory;
  }
  const double share = transit_share_bound(problem);
  if (!(share > 0.0)) return memory;
  if (store == TransitStore::kCalendar) {  // the calendar queue: its bound at the peak
    memory.transit = RandomTransit::bytes_bound(share * static_cast<double>(agents.N));
    return memory;
  }
  const double in_transit = share * static_cast<double>(agents.N);
  if (store == TransitStore::kPairQueues) {  // 8 bytes per agent, one FIFO per pair
    const double per_agent = sizeof(TimeBlock) / static_cast<double>(kTimesPerBlock);
    const auto pairs = static_cast<double>(n * (n - 1));
    memory.transit = 1.25 * (in_transit * per_agent + 2.0 * pairs * sizeof(TimeBlock));
    return memory;
  }
  // 12 bytes per agent; the FIFOs that can be non-empty at once: one per distinct delay, and one
  // per pair for the agents on the road at t = 0.
  const double per_agent = sizeof(ArrivalBlock) / static_cast<double>(kArrivalsPerBlock);
  double fifos = DelayQueues::delay_groups(delays);
  if (starts_in_transit(problem)) fifos += static_cast<double>(n * (n - 1));
  memory.transit = 1.25 * (in_transit * per_agent + 2.0 * fifos * sizeof(ArrivalBlock));
  return memory;
}

}  // namespace popsim
