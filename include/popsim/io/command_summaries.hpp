// The summary.json of each command (docs/outputs.md lists every key), built from the library's
// results so that the command line and the Python module's `summary` cannot disagree.
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim {

// popsim meanfield: the header, steps, lambda_updates, final and method.
nlohmann::ordered_json meanfield_summary_json(const Scenario& scenario,
                                              const MeanfieldResult& result,
                                              const QuantityContext& context, double wall_s);

// popsim simulate: the header, seed, N, method, events, events_per_s (tau-leap: agents_moved,
// leaps, leaps_per_s), lambda_updates, final.
nlohmann::ordered_json simulate_summary_json(const Scenario& scenario,
                                             const SimulationResult& result,
                                             const QuantityContext& context, double wall_s);

// popsim ensemble, one ensemble: the header, replicates, threads, threads_requested, seed, N,
// store_bytes.
nlohmann::ordered_json ensemble_summary_json(const Scenario& scenario, int replicates,
                                             ThreadCount threads, std::size_t store_bytes,
                                             double wall_s);

// popsim validate: the header, the columns of validation.csv as arrays, slope, slope_ci,
// slope_range, errors_decrease, errors_decrease_beyond_noise, verdict, reason, pass, replicates,
// threads, threads_requested, seed, method. `rows` is not empty.
nlohmann::ordered_json validation_summary_json(const Scenario& scenario,
                                               const std::vector<ValidationRow>& rows,
                                               const ValidationVerdict& verdict,
                                               ThreadCount threads, double wall_s);

}  // namespace popsim
