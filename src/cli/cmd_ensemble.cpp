// popsim ensemble SCENARIO [--out DIR] [--replicates R] [--threads K] [--seed S] [--resume]
//                 [--sweep KEY=V1,V2,...]...
// R replicates of the exact agent simulation, replicate r drawing from stream(seed, r);
// DIR/ensemble.csv holds mean, sd and type-7 quantiles per output time and quantity, the same
// bytes for any thread count (and any number of MPI ranks). With sweeps, one ensemble per
// point of the cartesian product in DIR/<key>=<value>/..., indexed by DIR/sweep.csv; all
// points share one thread pool. Finished replicates go to DIR/.checkpoint as they finish;
// --resume continues from there.
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/core/error.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/sweep_table.hpp"

namespace popsim::cli {
namespace {

struct EnsembleOptions : CommandOptions {
  std::vector<std::string> sweeps;
};

// One loaded scenario per sweep point (the sweep's overrides win over --set and
// --seed).
struct Plan {
  Scenario base;
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
  std::vector<Scenario> scenarios;
  std::vector<int> replicates;
  int threads = 1;
};

// A sweep point's scenario; a bad swept key or value is reported against
// --sweep.
Scenario load_point(const std::string& path, const GlobalOptions& global,
                    const std::vector<Override>& overrides, const SweepPoint& point) {
  if (point.overrides.empty()) return load_for_command(path, global, overrides);
  try {
    return load_for_command(path, global, overrides);
  } catch (const InputError& e) {
    throw InputError(InputLocation{"command line", 0, "--sweep"},
                     "sweep point " + point.folder + ": " + e.what());
  }
}

Plan make_plan(const EnsembleOptions& options, const GlobalOptions& global) {
  Plan plan;
  const std::vector<Override> extra = options.seed_override();
  plan.base = load_for_command(options.scenario, global, extra);
  for (const std::string& sweep : options.sweeps) plan.axes.push_back(parse_sweep(sweep));
  plan.points = expand_sweep(plan.axes);
  for (const SweepPoint& point : plan.points) {
    std::vector<Override> overrides = extra;
    overrides.insert(overrides.end(), point.overrides.begin(), point.overrides.end());
    plan.scenarios.push_back(load_point(options.scenario, global, overrides, point));
    const int replicates = options.replicates.value_or(plan.scenarios.back().ensemble.replicates);
    check_replicates(replicates, options.replicates ? "--replicates" : "ensemble.replicates");
    plan.replicates.push_back(replicates);
  }
  plan.threads = options.thread_count();
  return plan;
}

// What decides the results of each point, for the checkpoint's plan.
nlohmann::ordered_json plan_ensembles(const Plan& plan) {
  nlohmann::ordered_json ensembles = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < plan.scenarios.size(); ++k)
    ensembles.push_back({{"folder", plan.points[k].folder},
                         {"seed", plan.scenarios[k].agents.seed},
                         {"N", plan.scenarios[k].agents.N},
                         {"method", plan.scenarios[k].agents.method},
                         {"replicates", plan.replicates[k]}});
  return ensembles;
}

nlohmann::ordered_json point_summary(const Plan& plan, std::size_t k, double wall_s,
                                     const AgentEnsembles& run) {
  const Scenario& scenario = plan.scenarios[k];
  nlohmann::ordered_json summary = summary_header("ensemble", scenario, wall_s);
  summary["replicates"] = plan.replicates[k];
  summary["threads"] = plan.threads;
  summary["seed"] = scenario.agents.seed;
  summary["N"] = scenario.agents.N;
  summary["store_bytes"] = run.stores[k].bytes();
  nlohmann::ordered_json sweep = nlohmann::ordered_json::object();
  for (const Override& o : plan.points[k].overrides) sweep[o.key] = o.value;
  if (!plan.axes.empty()) summary["sweep"] = sweep;
  return summary;
}

nlohmann::ordered_json sweep_summary(const Plan& plan, double wall_s, const AgentEnsembles& run) {
  nlohmann::ordered_json summary = summary_header("ensemble", plan.base, wall_s);
  summary["replicates"] = plan.replicates;
  summary["threads"] = plan.threads;
  summary["seed"] = plan.base.agents.seed;
  summary["events"] = run.events;
  summary["points"] = nlohmann::ordered_json::array();
  for (const SweepPoint& point : plan.points) summary["points"].push_back(point.folder);
  return summary;
}

void write_outputs(const Plan& plan, const std::filesystem::path& folder, const AgentEnsembles& run,
                   double wall_s) {
  std::vector<EnsembleStatistics> statistics;
  for (std::size_t k = 0; k < plan.scenarios.size(); ++k) {
    const Scenario& scenario = plan.scenarios[k];
    const std::vector<Vector> equilibria = nash_equilibria(scenario.game);
    statistics.push_back(ensemble_statistics(
        run.stores[k], QuantityContext{scenario.game, scenario.protocol, equilibria},
        plan.threads));
  }
  for (std::size_t k = 0; k < plan.scenarios.size(); ++k) {
    const auto point_folder = folder / plan.points[k].folder;
    write_file_atomically(point_folder / "ensemble.csv", ensemble_csv(statistics[k]));
    write_json_atomically(point_folder / "summary.json", point_summary(plan, k, wall_s, run));
  }
  if (!plan.axes.empty()) {
    write_file_atomically(folder / "sweep.csv", sweep_csv(plan.axes, plan.points, statistics));
    write_json_atomically(folder / "summary.json", sweep_summary(plan, wall_s, run));
  }
}

int run_ensemble_command(const EnsembleOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = make_plan(options, global);
  check_agent_ensembles(plan.scenarios);  // every input error before the checkpoint exists
  const auto folder = output_folder(options.out, plan.base, "ensemble");
  BatchCheckpoint checkpoint(folder, "ensemble", plan_ensembles(plan), options, global);
  const std::optional<AgentEnsembles> run =
      checkpoint.run(plan.scenarios, plan.replicates, plan.threads, global.quiet);
  if (!run) return kInterrupted;
  if (!is_output_rank()) return kSuccess;  // rank 0 writes everything
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(plan, folder, *run, wall_s);
  checkpoint.remove();
  long total = 0;
  for (int r : plan.replicates) total += r;
  if (!global.quiet)
    fmt::print("ensemble: {} replicates{} on {} thread{}{}, {} events in {:.3f} s; wrote {}\n",
               total,
               plan.axes.empty() ? "" : fmt::format(" over {} sweep points", plan.points.size()),
               plan.threads, plan.threads == 1 ? "" : "s",
               process_count() > 1 ? fmt::format(" x {} ranks", process_count()) : "", run->events,
               wall_s, folder.string());
  return kSuccess;
}

const RegisterCommand registration{Command{
    "ensemble", 40, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
      auto* sub = app.add_subcommand("ensemble",
                                     "R replicates of the agent simulation: "
                                     "mean, sd and quantiles over time");
      auto options = std::make_shared<EnsembleOptions>();
      add_command_options(sub, *options, "ensemble", OptionSet::batch,
                          "number of replicates (default: the scenario's ensemble.replicates)");
      sub->add_option("--sweep", options->sweeps,
                      "one ensemble per value, KEY=V1,V2,... (repeatable: "
                      "cartesian product)")
          ->type_name("KEY=V1,V2,...")
          ->allow_extra_args(false);  // one KEY=... per --sweep; commas are ours to split
      return [options, &global] { return run_ensemble_command(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
