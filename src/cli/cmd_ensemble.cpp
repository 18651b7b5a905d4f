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
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/core/error.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/memory_estimate.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/io/ensemble_csv.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/sweep_summary.hpp"
#include "popsim/io/sweep_table.hpp"
#include "popsim/scenario/plan.hpp"

namespace popsim::cli {
namespace {

struct EnsembleOptions : CommandOptions {
  std::vector<std::string> sweeps;
  SweepMetricFlags metric_flags;
};

// The plan of the batch and the threads it runs on.
struct Plan {
  Scenario base;
  EnsemblePlan batch;
  ThreadCount threads;
  SweepMetricOptions metrics;
};

Plan make_plan(const EnsembleOptions& options, const GlobalOptions& global) {
  Plan plan;
  const ScenarioDocument document =
      document_for_command(options.scenario, global, options.seed_override());
  const ScenarioLimits limits = limits_for(global);
  plan.base = document.scenario(Uses::kAgents | Uses::kEnsemble, limits);
  std::vector<SweepAxis> axes;
  for (const std::string& sweep : options.sweeps) axes.push_back(parse_sweep(sweep));
  plan.batch = plan_ensembles(document, axes, options.replicate_count(), limits);
  print_notes(plan.batch.notes, global);
  plan.threads = thread_count(options.threads, global.quiet);
  plan.metrics = sweep_metric_options(options.metric_flags, !axes.empty());
  return plan;
}

// What decides the results of each point, for the checkpoint's plan.
nlohmann::ordered_json checkpoint_plan(const Plan& plan) {
  nlohmann::ordered_json ensembles = nlohmann::ordered_json::array();
  for (const PlannedEnsemble& e : plan.batch.ensembles)
    ensembles.push_back({{"folder", e.point.folder},
                         {"seed", e.scenario.agents.seed},
                         {"N", e.scenario.agents.N},
                         {"method", method_name(e.scenario.agents.method)},
                         {"replicates", e.replicates}});
  return ensembles;
}

nlohmann::ordered_json point_summary(const Plan& plan, std::size_t k, double wall_s,
                                     const AgentEnsembles& run, const PointMetrics& metrics) {
  const PlannedEnsemble& e = plan.batch.ensembles[k];
  nlohmann::ordered_json summary =
      ensemble_summary_json(e.scenario, e.replicates, plan.threads, run.stores[k].bytes(), wall_s);
  if (!plan.batch.axes.empty()) {
    summary["sweep"] = sweep_point_json(e.point);
    summary["metrics"] = ensemble_metrics_json(metrics, plan.metrics);
  }
  return summary;
}

nlohmann::ordered_json sweep_summary(const Plan& plan, double wall_s, const AgentEnsembles& run) {
  nlohmann::ordered_json summary = summary_header("ensemble", plan.base, wall_s);
  summary["replicates"] = plan.batch.replicates();
  put_threads(summary, plan.threads);
  summary["seed"] = plan.base.agents.seed;
  summary["events"] = run.events;
  summary["points"] = nlohmann::ordered_json::array();
  for (const PlannedEnsemble& e : plan.batch.ensembles) summary["points"].push_back(e.point.folder);
  return summary;
}

void write_outputs(const Plan& plan, const std::filesystem::path& folder, const AgentEnsembles& run,
                   double wall_s) {
  const std::vector<PlannedEnsemble>& ensembles = plan.batch.ensembles;
  std::vector<EnsembleStatistics> statistics;
  std::vector<SweepPoint> points;
  std::vector<PointMetrics> metrics;
  for (std::size_t k = 0; k < ensembles.size(); ++k) {
    const Scenario& scenario = ensembles[k].scenario;
    points.push_back(ensembles[k].point);
    const PathQuantities quantities(scenario);
    statistics.push_back(
        ensemble_statistics(run.stores[k], quantities.context(), plan.threads.used));
    if (!plan.batch.axes.empty())
      metrics.push_back(
          ensemble_point_metrics(scenario, run.stores[k], quantities.equilibria(), plan.metrics));
  }
  for (std::size_t k = 0; k < ensembles.size(); ++k) {
    const auto point_folder = folder / ensembles[k].point.folder;
    write_file_atomically(point_folder / "ensemble.csv",
                          ensemble_csv(statistics[k], ensembles[k].point.overrides));
    write_json_atomically(
        point_folder / "summary.json",
        point_summary(plan, k, wall_s, run, metrics.empty() ? PointMetrics{} : metrics[k]));
  }
  if (!plan.batch.axes.empty()) {
    write_file_atomically(folder / "sweep.csv",
                          sweep_csv(plan.batch.axes, points, statistics, metrics));
    write_json_atomically(folder / "summary.json", sweep_summary(plan, wall_s, run));
  }
}

int run_ensemble_command(const EnsembleOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const Plan plan = make_plan(options, global);
  const std::vector<AgentRun> runs = plan.batch.runs();
  check_agent_ensembles(runs);  // every input error before the checkpoint exists
  const BatchMemory memory = batch_memory(runs, plan.batch.replicates(), plan.threads.used);
  guard_memory("this ensemble", plan.base, memory.total(), memory.transit,
               plan.base.origin.locate("agents.N"), global);
  const auto folder = output_folder(options.out, plan.base, "ensemble");
  BatchCheckpoint checkpoint(folder, "ensemble", checkpoint_plan(plan), options, global);
  const std::optional<AgentEnsembles> run =
      checkpoint.run(runs, plan.batch.replicates(), plan.threads.used, global.quiet);
  if (!run) return kInterrupted;
  if (!is_output_rank()) return kSuccess;  // rank 0 writes everything
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(plan, folder, *run, wall_s);
  checkpoint.remove();
  long total = 0;
  for (int r : plan.batch.replicates()) total += r;
  if (!global.quiet)
    fmt::print(
        "ensemble: {} replicates{} on {} thread{}{}, {} events in {:.3f} s; wrote {}\n", total,
        plan.batch.axes.empty() ? ""
                                : fmt::format(" over {} sweep points", plan.batch.ensembles.size()),
        plan.threads.used, plan.threads.used == 1 ? "" : "s",
        process_count() > 1 ? fmt::format(" x {} ranks", process_count()) : "", run->events, wall_s,
        folder.string());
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
      add_sweep_metric_options(sub, options->metric_flags);
      return [options, &global] { return run_ensemble_command(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
