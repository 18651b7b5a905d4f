// Pieces of summary.json shared by every command (docs/outputs.md lists every key), and writing
// a JSON file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/analysis/quantities.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/ensemble/ensemble.hpp"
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

// "threads" (used) and "threads_requested" (as asked for) of a summary.json.
void put_threads(nlohmann::ordered_json& summary, ThreadCount threads);

// A number, or null when it is NaN or infinite (JSON has neither).
nlohmann::ordered_json json_number(double value);

// Pretty-printed JSON (2-space indent, trailing newline), written atomically
// (core/atomic_file.hpp).
void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace popsim
