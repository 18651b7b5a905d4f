// popsim simulate SCENARIO [--out DIR] [--seed S]: one stochastic run of N agents (exact or
// tau-leap, as agents.method says),
// written as trajectory.csv and summary.json. The run draws from stream(seed, 0), so the same
// seed gives the same trajectory.csv bytes (summary.json differs only in wall_s and
// events_per_s). Ctrl-C stops the run within a few thousand events; nothing is written then.
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/agents/memory_estimate.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/core/random.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/trajectory_csv.hpp"

namespace popsim::cli {
namespace {

double per_second(std::uint64_t count, double wall_s) {
  return wall_s > 0.0 ? static_cast<double>(count) / wall_s : 0.0;
}

// What the run did, for the line popsim prints.
std::string work_done(const Scenario& scenario, const SimulationResult& result) {
  if (scenario.agents.method == AgentMethod::kTauLeap)
    return fmt::format("{} leaps in {:.3f} s ({:.3g} leaps/s), {} agents moved", result.leaps,
                       result.wall_s, per_second(result.leaps, result.wall_s), result.events);
  return fmt::format("{} events in {:.3f} s ({:.3g} events/s)", result.events, result.wall_s,
                     per_second(result.events, result.wall_s));
}

int run_simulate(const CommandOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario scenario =
      load_for_command(options.scenario, global, Uses::kAgents, options.seed_override());
  const SimulationMemory memory = simulation_memory(scenario, scenario.agents);
  guard_memory("this simulation", scenario, memory.total(), memory.transit,
               scenario.origin.locate("agents.N"), global);

  Engine engine = stream(scenario.agents.seed, 0);
  // main's SIGINT/SIGTERM handler sets the stop request the simulator polls; Interrupted makes
  // main exit 130 with nothing written.
  const SimulationResult result = simulate_agents(scenario, scenario.agents, engine);
  if (result.interrupted) throw Interrupted();

  const PathQuantities quantities(scenario);
  const QuantityContext context = quantities.context();
  const auto folder = output_folder(options.out, scenario, "simulate");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(folder / "trajectory.csv", trajectory_csv(result.path, context));
  write_json_atomically(folder / "summary.json",
                        simulate_summary_json(scenario, result, context, wall_s));
  if (!global.quiet)
    fmt::print("simulate: N = {}, {}; wrote {}\n", scenario.agents.N, work_done(scenario, result),
               folder.string());
  return kSuccess;
}

const RegisterCommand registration{
    Command{"simulate", 30, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
              auto* sub = app.add_subcommand("simulate", "one stochastic run of N agents");
              auto options = std::make_shared<CommandOptions>();
              add_command_options(sub, *options, "simulate", OptionSet::single_run);
              return [options, &global] { return run_simulate(*options, global); };
            }}};

}  // namespace
}  // namespace popsim::cli
