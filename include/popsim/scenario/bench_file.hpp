// Reading a tune-bench file (docs/tuning.md, "Bench files"): top-level keys, [thresholds],
// [agents], then [[games]] (scenario files, relative to the bench file) and [[policies]] ([rate]
// tables), in file order.
#pragma once

#include <string>

#include "popsim/tuning/bench_spec.hpp"

namespace popsim {

// Reads and checks a bench file. Throws InputError naming the file, line and key (of the bench
// file, or of a game file).
BenchSpec load_bench(const std::string& path);

}  // namespace popsim
