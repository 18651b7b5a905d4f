// The C++ side of the Python module's overhead rows (bench/python_overhead.py times the Python
// side, tools/bench_suite.py puts them together): the library calls that popsim.meanfield()
// and popsim.simulate() make (src/python/commands.cpp), from a scenario document parsed once,
// as a popsim.Scenario holds it: read and check it, run the engine, find the Nash equilibria,
// derive storage and dist_ne for every row, build the summary. What Python adds on top is the
// overhead.
#include <benchmark/benchmark.h>

#include <exception>
#include <string>
#include <vector>

#include "bench_paths.hpp"
#include "popsim/analysis/nash.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/run.hpp"

namespace popsim {
namespace {

const std::string kFig1 = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/paper/fig1.toml";

// The derived columns of every row, as the module keeps them; returns their sum (kept alive).
double derive(const Trajectory& path, const QuantityContext& context) {
  std::vector<double> row(trajectory_quantities(context, path.strategies()).size());
  double sum = 0.0;
  for (Index r = 0; r < path.rows(); ++r) {
    trajectory_quantities_row(path, r, context, row.data());
    sum += row.back();
  }
  return sum;
}

void BM_PythonBaselineMeanfieldFig1(benchmark::State& state) {
  const ScenarioDocument document = ScenarioDocument::from_file(kFig1);  // T = 30
  for (auto _ : state) {
    const Scenario scenario = document.scenario(Uses::kMeanfield);
    const MeanfieldResult result = solve_meanfield(scenario);
    const PathQuantities quantities(scenario);  // the equilibria, as the module finds them
    const QuantityContext context = quantities.context();
    benchmark::DoNotOptimize(derive(result.path, context));
    benchmark::DoNotOptimize(meanfield_summary_json(scenario, result, context, 0.0).dump());
  }
}
BENCHMARK(BM_PythonBaselineMeanfieldFig1)->Unit(benchmark::kMillisecond);

// Argument: N (fig1, T = 30, stream (seed, 0) as popsim simulate).
void BM_PythonBaselineSimulateFig1(benchmark::State& state) {
  ScenarioDocument document = ScenarioDocument::from_file(kFig1);
  try {
    document.set(Override{"agents.N", std::to_string(state.range(0))});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) {
    const Scenario scenario = document.scenario(Uses::kAgents);
    Engine engine = stream(scenario.agents.seed, 0);
    const SimulationResult result = simulate_agents(scenario, engine);
    const PathQuantities quantities(scenario);  // the equilibria, as the module finds them
    const QuantityContext context = quantities.context();
    benchmark::DoNotOptimize(derive(result.path, context));
    benchmark::DoNotOptimize(simulate_summary_json(scenario, result, context, 0.0).dump());
  }
}
BENCHMARK(BM_PythonBaselineSimulateFig1)
    ->Arg(1000000)
    ->Arg(10000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace popsim
