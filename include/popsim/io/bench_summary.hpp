// summary.json of popsim tune-bench: the bench's settings and every case's metrics.
#pragma once

#include <nlohmann/json.hpp>

#include "popsim/ensemble/ensemble.hpp"
#include "popsim/tuning/bench_run.hpp"

namespace popsim {

nlohmann::ordered_json bench_summary_json(const BenchSpec& spec, const BenchResults& results,
                                          ThreadCount threads, double wall_s);

}  // namespace popsim
