// Pieces of summary.json shared by every command (INTERFACE.md, "Output files").
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/core/trajectory.hpp"
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/model/rate/policy.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

// {"command", "scenario", "version", "wall_s"}; callers append their own keys.
nlohmann::ordered_json summary_header(const std::string& command, const Scenario& scenario,
                                      double wall_s);

// [[t, lambda], ...], starting with [0, lambda_0].
nlohmann::ordered_json rate_updates_json(const std::vector<RateUpdate>& updates);

// The last row of a trajectory as {"t": ..., "x1": ..., ..., "dist_ne": ...}; undefined
// quantities are null.
nlohmann::ordered_json final_row_json(const Trajectory& path, const QuantityContext& context);

}  // namespace popsim
