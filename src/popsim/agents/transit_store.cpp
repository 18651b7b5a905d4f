#include "popsim/agents/detail/transit_store.hpp"

#include "popsim/agents/detail/staged_transit.hpp"
#include "popsim/agents/detail/transit_pairs.hpp"

namespace popsim {

namespace {

// Chains of at most this many stages are faster in counted stages than in the calendar (fig1,
// N = 10^6: bench/RESULTS.md, BM_Fig1ExactLaw).
constexpr int kStagesFasterUpTo = 1;

}  // namespace

TransitStore transit_store_for(const Problem& problem, const Delays& delays) {
  if (delays.all_fixed())
    return problem.population_count() == 1 && problem.strategies() == 3
               ? TransitStore::kPairQueues
               : TransitStore::kDelayQueues;
  if (!counted_stages_fit(problem, delays)) return TransitStore::kCalendar;
  const TransitPairs pairs(delays);
  for (int q = 0; q < pairs.queues(); ++q)
    if (delays.law_of(pairs.from(q), pairs.to(q)).stages() > kStagesFasterUpTo)
      return TransitStore::kCalendar;
  return TransitStore::kStages;
}

}  // namespace popsim
