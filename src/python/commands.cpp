// check, meanfield and simulate as library calls, each run as interrupt.hpp says: the same
// calls, with the same seed, as the command line's check, meanfield and simulate, so the same
// numbers (and, through results.cpp's csv(), the same file bytes).
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "commands.hpp"
#include "interrupt.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/core/random.hpp"
#include "popsim/ensemble/progress.hpp"
#include "popsim/io/check_report.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/scenario/run.hpp"
#include "results.hpp"
#include "scenario_handle.hpp"

namespace popsim::python {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

ScenarioHandle with_seed(const ScenarioHandle& handle, std::optional<std::uint64_t> seed) {
  if (!seed) return handle;
  ScenarioHandle seeded = handle;
  seeded.set("agents.seed", std::to_string(*seed));  // what the command line's --seed does
  return seeded;
}

namespace {

// The result of a command that makes one path (MeanfieldResult, SimulationResult) with its
// summary.json, which reads the path's last row before the path moves into the data; wall_s
// is the whole of the C++ work, the derived columns included (what the bench's overhead rows
// subtract from the time of the Python call).
template <class Result, class SummaryOf>
std::unique_ptr<PathData> path_data(const Scenario& scenario, Result& result, SummaryOf summary_of,
                                    Clock::time_point start) {
  PathQuantities quantities(scenario);
  nlohmann::ordered_json summary = summary_of(scenario, result, quantities.context(), 0.0);
  auto data = std::make_unique<PathData>(std::move(quantities), scenario, std::move(result.path),
                                         result.rate_updates, "");
  summary["wall_s"] = seconds_since(start);
  data->summary = summary.dump();
  return data;
}

std::string check(const ScenarioHandle& handle) {
  std::string json;
  run_interruptible([&] {
    const Scenario scenario = handle.load(Uses::kEverything);
    json = check_json(scenario, analyze(scenario)).dump();
  });
  return json;
}

std::unique_ptr<PathData> meanfield(const ScenarioHandle& handle) {
  std::unique_ptr<PathData> data;
  run_interruptible([&] {
    const auto start = Clock::now();
    const Scenario scenario = handle.load(Uses::kMeanfield);
    MeanfieldResult result = solve_meanfield(scenario);
    data = path_data(scenario, result, &meanfield_summary_json, start);
  });
  return data;
}

std::unique_ptr<PathData> simulate(const ScenarioHandle& handle,
                                   std::optional<std::uint64_t> seed) {
  std::unique_ptr<PathData> data;
  run_interruptible([&] {
    const auto start = Clock::now();
    const Scenario scenario = with_seed(handle, seed).load(Uses::kAgents);
    Engine engine = stream(scenario.agents.seed, 0);  // replicate 0, as popsim simulate
    SimulationResult result = simulate_agents(scenario, engine);
    if (result.interrupted) throw Interrupted();
    data = path_data(scenario, result, &simulate_summary_json, start);
  });
  return data;
}

}  // namespace

void bind_commands(py::module_& m) {
  m.def("check", &check, py::arg("scenario"));
  m.def("meanfield", &meanfield, py::arg("scenario"));
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("seed") = py::none());
  m.def("progress_line", &progress_line, py::arg("label"), py::arg("done"), py::arg("total"),
        py::arg("elapsed_s"), py::arg("width"));
  bind_batch_commands(m);
}

}  // namespace popsim::python
