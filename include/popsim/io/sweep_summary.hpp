// The keys that a sweep point's summary.json adds (docs/outputs.md, "Sweeps"): `sweep`, the
// point's values, and `metrics`, what tuning/sweep_metrics.hpp measures of it.
#pragma once

#include <nlohmann/json.hpp>

#include "popsim/scenario/sweep.hpp"
#include "popsim/tuning/sweep_metrics.hpp"

namespace popsim {

// {"<key>": "<value as given>", ...}, in axis order.
nlohmann::ordered_json sweep_point_json(const SweepPoint& point);

// An ensemble's metrics: the options, `paths`, `reached`, and each metric's mean, sd and ci95
// over the replicates (null where undefined).
nlohmann::ordered_json ensemble_metrics_json(const PointMetrics& metrics,
                                             const SweepMetricOptions& options);

// The mean field's: the options, `reached`, and each metric's one value (null where undefined).
nlohmann::ordered_json path_metrics_json(const OnePathMetrics& metrics,
                                         const SweepMetricOptions& options);

}  // namespace popsim
