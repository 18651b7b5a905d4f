// Which store the exact engine keeps its travellers in, chosen here only (with_exact_engine and
// the memory estimate ask): fixed delays the FIFOs per pair (TransitQueues); exponential laws
// counted stages (StagedTransit), where they fit; every other random law, Erlang included, the
// calendar queue of arrival times (RandomTransit). The choice between the last two is measured
// (bench/RESULTS.md, "Random transit times"): counted stages cost a store event per stage, k per
// trip, the calendar one push and one pop per trip plus k exponentials for its draw; on fig1 at
// N = 10^6 stages were faster for exponential trips (k = 1) and slower from k = 2 on.
#pragma once

#include "popsim/model/delays.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

enum class TransitStore { kQueues, kStages, kCalendar };

// The store for the exact engine of `problem`, `delays` its flat delays: counted stages when
// they fit (counted_stages_fit) and every chain has at most kStagesFasterUpTo stages
// (transit_store.cpp), else the calendar for random laws.
TransitStore transit_store_for(const Problem& problem, const Delays& delays);

}  // namespace popsim
