// Tau-leaping with transit buckets (agents.method = "tau-leap", step agents.tau): N agents as
// integer counts advanced in leaps of length tau, each leap drawing every strategy's
// departures as one multinomial of its count (tau_leap_engine.hpp) and holding the agents in
// transit in per-pair ring buffers of per-step buckets (tau_leap_buckets.hpp). Cost per leap
// O(n^2) whatever N (10^12 agents cost what 10^6 do), memory O(n^2 d_max / tau). The law is the
// model's up to a bias in tau: second order for midpoint leaping (the default, payoffs at a
// predicted midpoint of each leap), first order for the plain scheme (payoffs at its start).
//
// Same result and output semantics as simulate_exact (simulate.hpp): rows at k * output_step,
// policy observed at k * control_step, events = agents departed + arrived. Output and control
// steps must be whole multiples of tau, so that every row and every control time falls on the
// end of a leap.
#pragma once

#include "popsim/agents/simulate.hpp"
#include "popsim/core/random.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

// Which rates a leap uses: those at its start (first order in tau), or those at a predicted
// midpoint state (midpoint leaping, second order; tau_leap_engine.hpp).
enum class TauLeapScheme { kFirstOrder, kMidpoint };

// Draws only from `engine`. Throws InputError for the inputs simulate_exact rejects and those
// check_tau_leap_inputs rejects; RuntimeFailure when the switch rates stop being finite
// (checked at every leap).
SimulationResult simulate_tau_leap(const Scenario& scenario, Engine& engine,
                                   const SimulationOptions& options = {},
                                   TauLeapScheme scheme = TauLeapScheme::kMidpoint);

// The tau-specific checks: agents.tau positive and finite, at most 10^9 leaps to the horizon,
// time.output_step and agents.control_step whole multiples of tau (within 1e-9 relative), and
// at most 10^8 transit-bucket slots (n^2 d_max / tau). InputError names agents.tau.
void check_tau_leap_inputs(const Scenario& scenario);

// The simulator agents.method names: simulate_exact or simulate_tau_leap.
SimulationResult simulate_agents(const Scenario& scenario, Engine& engine,
                                 const SimulationOptions& options = {});

// Everything simulate_agents checks before running, without running (ensembles call it before
// starting their threads).
void check_agent_inputs(const Scenario& scenario);

}  // namespace popsim
