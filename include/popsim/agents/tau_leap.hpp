// Tau-leaping with transit buckets (agents.method = "tau-leap", step agents.tau): N agents as
// integer counts advanced in leaps of length tau, each leap drawing every strategy's
// departures as one multinomial of its count (detail/tau_leap_engine.hpp) and holding the agents
// in transit in per-pair ring buffers of per-step buckets (detail/tau_leap_buckets.hpp). Cost
// per leap O(n^2) whatever N (10^12 agents cost what 10^6 do), memory O(n^2 d_max / tau). The
// law is the model's up to a bias in tau: second order for midpoint leaping (the default,
// payoffs at a predicted midpoint of each leap), first order for the plain scheme (payoffs at
// its start).
//
// Same result and output semantics as simulate_exact (simulate.hpp): rows at k * output_step,
// policy observed at k * control_step, events = agents departed + arrived. Output and control
// steps must be whole multiples of tau, so that every row and every control time falls on the
// end of a leap.
#pragma once

#include "popsim/agents/simulate.hpp"
#include "popsim/core/random.hpp"

namespace popsim {

// The scheme is agents.scheme. Draws only from `engine`. Throws as simulate_agents does.
SimulationResult simulate_tau_leap(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                   const SimulationOptions& options = {});

// The tau-specific part of check_agents: agents.tau positive and finite, at most 10^9 leaps to
// the horizon, time.output_step and agents.control_step whole multiples of tau (within 1e-9
// relative), and at most 10^8 transit-bucket slots (n^2 d_max / tau). Keyed agents.tau.
void check_tau_leap(const Problem& problem, const AgentSpec& agents, Violations& out);

}  // namespace popsim
