// The memory an agent simulation will hold at its peak, estimated before it runs, so that a run
// that cannot fit is refused with a reason instead of growing until the machine gives out.
#pragma once

#include <cstdint>

#include "popsim/agents/simulate.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

struct SimulationMemory {
  double transit = 0.0;  // exact: arrival times of the agents in transit; tau-leap: buckets
  double path = 0.0;     // the rows of the output path
  Index rows = 0;        // output rows
  double total() const { return transit + path; }
};

// Bytes of one run. Exact with fixed delays, per store (transit_store_for): three strategies of
// one population 8 bytes per agent in transit in 1 KiB blocks of 127, at most two partly used
// blocks per pair; every other game 12 bytes per agent in blocks of 84, at most two partly used
// blocks per FIFO (one per distinct delay, one per pair for the agents on the road at t = 0);
// both with the pool grown by a quarter at a time, for a share in transit of at most
// lambda_max d_max (an agent leaves at most at rate lambda, since admissible switch
// probabilities sum to at most 1, and arrives within d_max), capped at 1; policies that may
// raise lambda count every agent. Random transit times on the heap: 16 bytes per agent in
// transit, twice that for the vector's doubling.
// Exponential and Erlang laws in counted stages (counted_stages_fit): their cells, whatever N.
// Tau-leap: its bucket slots, whatever N.
SimulationMemory simulation_memory(const Problem& problem, const AgentSpec& agents);

}  // namespace popsim
