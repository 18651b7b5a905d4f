// What the command bindings share (commands.cpp, batch_commands.cpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "bindings.hpp"
#include "scenario_handle.hpp"

namespace popsim::python {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start);

// The handle with agents.seed = seed, when given.
ScenarioHandle with_seed(const ScenarioHandle& handle, std::optional<std::uint64_t> seed);

// ensemble, sweep, validate, tune_bench (batch_commands.cpp).
void bind_batch_commands(py::module_& m);

}  // namespace popsim::python
