// popsim meanfield SCENARIO [--out DIR] [--sweep KEY=V1,V2,...]... [--threads K]: the mean-field
// delay differential equation on the scenario's output grid. Writes DIR/trajectory.csv and
// DIR/summary.json (docs/outputs.md); with sweeps, one solve per point of the cartesian product
// into DIR/<key>=<value>/..., in parallel over the points, indexed by DIR/sweep.csv.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/sweep_summary.hpp"
#include "popsim/io/sweep_table.hpp"
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/plan.hpp"
#include "popsim/tuning/meanfield_batch.hpp"

namespace popsim::cli {
namespace {

struct MeanfieldCommandOptions {
  std::string scenario;
  std::optional<std::string> out;
  std::vector<std::string> sweeps;
  std::optional<std::string> threads;
  SweepMetricFlags metric_flags;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_single(const MeanfieldCommandOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  sweep_metric_options(options.metric_flags, false);  // refuses the sweep-only options
  if (options.threads)
    throw InputError(InputLocation{"command line", 0, "--threads"},
                     "applies to sweeps only, which solve their points in parallel (give --sweep "
                     "KEY=V1,V2,...); one solve runs on one thread");
  const Scenario scenario = load_for_command(options.scenario, global, Uses::kMeanfield);
  const MeanfieldResult result = solve_meanfield(scenario, scenario.meanfield);
  const PathQuantities quantities(scenario);
  const QuantityContext context = quantities.context();
  const std::string csv = trajectory_csv(result.path, context);
  const double wall_s = seconds_since(start);
  const std::filesystem::path folder = output_folder(options.out, scenario, "meanfield");
  write_file_atomically(folder / "trajectory.csv", csv);
  write_json_atomically(folder / "summary.json",
                        meanfield_summary_json(scenario, result, context, wall_s));
  if (!global.quiet)
    fmt::print("popsim meanfield: {} rows, {} steps, {} rate update(s) -> {}\n", result.path.rows(),
               result.steps, result.lambda_updates.size() - 1, folder.string());
  return kSuccess;
}

// One solve per sweep point on `threads` threads; the first failure, in point order, is
// rethrown naming its point.
std::vector<MeanfieldResult> solve_points(const std::vector<PlannedPoint>& points, int threads) {
  std::vector<MeanfieldRun> runs;
  for (const PlannedPoint& p : points) runs.push_back({&p.scenario, p.scenario.meanfield});
  std::vector<MeanfieldOutcome> outcomes = solve_meanfields(runs, threads);
  std::vector<MeanfieldResult> results;
  for (std::size_t k = 0; k < points.size(); ++k) {
    try {
      if (outcomes[k].failure) std::rethrow_exception(outcomes[k].failure);
    } catch (const InputError& e) {
      throw sweep_point_error(points[k].point, e);
    } catch (const RuntimeFailure& e) {
      throw RuntimeFailure("sweep point " + points[k].point.folder + ": " + e.what());
    }
    results.push_back(std::move(outcomes[k].result));
  }
  return results;
}

int run_sweep(const MeanfieldCommandOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const ScenarioDocument document = document_for_command(options.scenario, global);
  std::vector<SweepAxis> axes;
  for (const std::string& sweep : options.sweeps) axes.push_back(parse_sweep(sweep));
  const SweepMetricOptions metric_options = sweep_metric_options(options.metric_flags, true);
  std::vector<std::string> notes;
  const std::vector<PlannedPoint> points =
      plan_points(document, axes, Uses::kMeanfield, limits_for(global), notes);
  print_notes(notes, global);
  const ThreadCount threads = thread_count(options.threads, global.quiet);
  const std::vector<MeanfieldResult> results = solve_points(points, threads.used);
  const double wall_s = seconds_since(start);

  // Named after the first point's scenario: the file's own values may be what a sweep replaces.
  const std::filesystem::path folder =
      output_folder(options.out, points.front().scenario, "meanfield");
  std::vector<SweepPoint> sweep_points;
  std::vector<FinalQuantities> finals;
  std::vector<OnePathMetrics> metrics;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Scenario& scenario = points[k].scenario;
    const PathQuantities quantities(scenario);
    const QuantityContext context = quantities.context();
    const Trajectory& path = results[k].path;
    sweep_points.push_back(points[k].point);
    finals.push_back(final_quantities(path, context));
    metrics.push_back(one_path_metrics(
        meanfield_bench_path(scenario, path, quantities.equilibria()), metric_options));
    nlohmann::ordered_json summary = meanfield_summary_json(scenario, results[k], context, wall_s);
    summary["sweep"] = sweep_point_json(points[k].point);
    summary["metrics"] = path_metrics_json(metrics.back(), metric_options);
    const auto point_folder = folder / points[k].point.folder;
    write_file_atomically(point_folder / "trajectory.csv", trajectory_csv(path, context));
    write_json_atomically(point_folder / "summary.json", summary);
  }
  write_file_atomically(folder / "sweep.csv",
                        meanfield_sweep_csv(axes, sweep_points, finals, metrics));
  nlohmann::ordered_json summary = summary_header("meanfield", points.front().scenario, wall_s);
  put_threads(summary, threads);
  summary["points"] = nlohmann::ordered_json::array();
  for (const PlannedPoint& p : points) summary["points"].push_back(p.point.folder);
  write_json_atomically(folder / "summary.json", summary);
  if (!global.quiet)
    fmt::print("popsim meanfield: {} sweep points on {} thread{} in {:.3f} s -> {}\n",
               points.size(), threads.used, threads.used == 1 ? "" : "s", wall_s, folder.string());
  return kSuccess;
}

CommandRunner install_meanfield(CLI::App& app, const GlobalOptions& global) {
  auto* sub = app.add_subcommand("meanfield", "the mean-field delay differential equation");
  auto options = std::make_shared<MeanfieldCommandOptions>();
  sub->add_option("SCENARIO", options->scenario, "scenario file (TOML)")->required();
  sub->add_option("--out", options->out, "output folder (default out/<name>/meanfield)")
      ->type_name("DIR")
      ->check(non_empty_folder());
  sub->add_option("--sweep", options->sweeps,
                  "one solve per value, KEY=V1,V2,... (repeatable: cartesian product)")
      ->type_name("KEY=V1,V2,...")
      ->allow_extra_args(false);
  sub->add_option("--threads", options->threads,
                  "sweeps: threads solving points at once (default: all cores)")
      ->type_name("K");
  add_sweep_metric_options(sub, options->metric_flags);
  return [options, &global] {
    return options->sweeps.empty() ? run_single(*options, global) : run_sweep(*options, global);
  };
}

const RegisterCommand kRegisterMeanfield{Command{"meanfield", 20, install_meanfield}};

}  // namespace
}  // namespace popsim::cli
