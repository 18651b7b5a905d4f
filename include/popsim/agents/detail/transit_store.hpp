// Which store the exact engine keeps its travellers in, chosen here only (with_exact_engine and
// the memory estimate ask): fixed delays FIFOs of arrivals, one per pair (PairQueues) for the
// three-strategy engine of one population, the paper's case, and one per distinct delay
// (DelayQueues) for every other; exponential laws counted stages (StagedTransit), where they fit;
// every other random law, Erlang included, the calendar queue of arrival times (RandomTransit). The
// choice between the last two is measured (bench/RESULTS.md, "Random transit times"): counted
// stages cost a store event per stage, k per trip, the calendar one push and one pop per trip plus
// k exponentials for its draw; on fig1 at N = 10^6 stages were faster for exponential trips (k = 1)
// and slower from k = 2 on. The choice between the first two is measured too ("Session 8: two
// transit stores"): the per-delay FIFOs make n = 10 to 100 9-15 % faster (a front over n - 1
// delays, not n (n - 1) pairs), but the three-strategy engine 8 % slower (its six pair fronts are a
// branch-free scan; the 12-byte (time, pair) entry costs more than an 8-byte time).
#pragma once

#include "popsim/model/delays.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

enum class TransitStore { kPairQueues, kDelayQueues, kStages, kCalendar };

// The store for the exact engine of `problem`, `delays` its flat delays. Fixed delays:
// kPairQueues exactly when the engine is the fixed-size three-strategy one (one population of
// three strategies: with_exact_engine's Size == 3), else kDelayQueues. Random laws: counted stages
// when they fit (counted_stages_fit) and every chain has at most kStagesFasterUpTo stages
// (transit_store.cpp), else the calendar for random laws.
TransitStore transit_store_for(const Problem& problem, const Delays& delays);

}  // namespace popsim
