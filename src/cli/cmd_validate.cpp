// popsim validate SCENARIO [--out DIR] [--N 1000,10000,...] [--replicates R] [--threads K]
//                 [--seed S] [--method exact|tau-leap]
// The agent simulation against the mean field: for each N, R replicates, the sup over the
// output grid of ||x_N(t) - x_mf(t)||_2, its mean and 95% interval, the error of the mean path,
// and the slope of log error against log N. Exit status 1 unless the slope lies in
// [-0.65, -0.35] and the errors decrease with N (the N^(-1/2) law of DESIGN.md section 1).
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/io/atomic_file.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim::cli {
namespace {

struct ValidateOptions {
  std::string scenario;
  std::optional<std::string> out;
  std::vector<Count> sizes;
  std::optional<int> replicates;
  std::optional<int> threads;
  std::optional<std::string> method;  // overrides agents.method
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;
};

nlohmann::ordered_json validate_summary(const Scenario& scenario,
                                        const std::vector<ValidationRow>& rows,
                                        const ValidationVerdict& verdict, int threads,
                                        double wall_s) {
  nlohmann::ordered_json summary = summary_header("validate", scenario, wall_s);
  nlohmann::ordered_json sizes = nlohmann::ordered_json::array(), means = sizes, cis = sizes,
                         mean_paths = sizes;
  for (const ValidationRow& row : rows) {
    sizes.push_back(row.N);
    means.push_back(row.sup_error_mean);
    cis.push_back(row.sup_error_ci95);
    mean_paths.push_back(row.mean_path_error);
  }
  summary["N"] = sizes;
  summary["sup_error_mean"] = means;
  summary["sup_error_ci95"] = cis;
  summary["mean_path_error"] = mean_paths;
  summary["slope"] = verdict.slope;
  summary["slope_range"] = {SlopeRange{}.low, SlopeRange{}.high};
  summary["errors_decrease"] = verdict.errors_decrease;
  summary["pass"] = verdict.pass;
  summary["replicates"] = rows.front().replicates;
  summary["threads"] = threads;
  summary["seed"] = scenario.agents.seed;
  summary["method"] = scenario.agents.method;
  return summary;
}

void print_table(const std::vector<ValidationRow>& rows, const ValidationVerdict& verdict) {
  fmt::print("{:>10} {:>10} {:>15} {:>15} {:>16}\n", "N", "replicates", "sup_error_mean",
             "sup_error_ci95", "mean_path_error");
  for (const ValidationRow& row : rows)
    fmt::print("{:>10} {:>10} {:>15.6g} {:>15.6g} {:>16.6g}\n", row.N, row.replicates,
               row.sup_error_mean, row.sup_error_ci95, row.mean_path_error);
  fmt::print("slope of log error vs log N: {:.4f} (pass: [{}, {}]); errors decrease: {}; {}\n",
             verdict.slope, SlopeRange{}.low, SlopeRange{}.high,
             verdict.errors_decrease ? "yes" : "no", verdict.pass ? "PASS" : "FAIL");
}

// What to run: the scenario once per size (through the loader, so that agents.N gets its
// checks), the replicates and threads.
struct ValidatePlan {
  Scenario base;
  std::vector<Count> sizes;
  std::vector<Scenario> scenarios;
  int replicates = 0;
  int threads = 1;
};

ValidatePlan make_plan(const ValidateOptions& options, const GlobalOptions& global) {
  ValidatePlan plan;
  std::vector<Override> extra;
  if (options.seed_option->count() > 0)
    extra.push_back({"agents.seed", std::to_string(options.seed)});
  if (options.method) extra.push_back({"agents.method", "\"" + *options.method + "\""});
  plan.base = load_for_command(options.scenario, global, extra);
  plan.sizes =
      validation_sizes(options.sizes.empty() ? plan.base.validate.N : options.sizes, "--N");
  plan.replicates = options.replicates.value_or(plan.base.validate.replicates);
  check_validation_replicates(plan.replicates,
                              options.replicates ? "--replicates" : "validate.replicates");
  plan.threads = options.threads.value_or(default_threads());
  check_threads(plan.threads, "--threads");
  for (Count n : plan.sizes) {
    std::vector<Override> with_size = extra;
    with_size.push_back({"agents.N", std::to_string(n)});
    plan.scenarios.push_back(load_for_command(options.scenario, global, with_size));
  }
  return plan;
}

int run_validate(const ValidateOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const ValidatePlan plan = make_plan(options, global);
  const Trajectory meanfield = solve_meanfield(plan.base).path;
  // A stop request throws Interrupted through here: main exits 130, nothing is written.
  const std::vector<int> replicates(plan.sizes.size(), plan.replicates);
  const auto progress = Progress::on_terminal(
      global.quiet, "validate", static_cast<long>(plan.sizes.size()) * plan.replicates);
  const AgentEnsembles run =
      run_agent_ensembles(plan.scenarios, replicates, plan.threads, progress.get());
  if (progress) progress->finish();
  std::vector<ValidationRow> rows;
  for (std::size_t k = 0; k < plan.sizes.size(); ++k)
    rows.push_back(validation_row(plan.sizes[k], run.stores[k], meanfield));
  const ValidationVerdict verdict = judge_validation(rows);

  const auto folder = output_folder(options.out, plan.base, "validate");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(folder / "validation.csv", validation_csv(rows));
  write_json_atomically(folder / "summary.json",
                        validate_summary(plan.base, rows, verdict, plan.threads, wall_s));
  if (!global.quiet) {
    print_table(rows, verdict);
    fmt::print("validate: {:.3f} s on {} thread{}; wrote {}\n", wall_s, plan.threads,
               plan.threads == 1 ? "" : "s", folder.string());
  }
  return verdict.pass ? kSuccess : kValidationFailed;
}

const RegisterCommand registration{Command{
    "validate", 50, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
      auto* sub = app.add_subcommand(
          "validate", "agents against the mean field: sup error ~ N^(-1/2)? (exit 1 if not)");
      auto options = std::make_shared<ValidateOptions>();
      sub->add_option("SCENARIO", options->scenario, "scenario file (TOML)")->required();
      sub->add_option("--out", options->out, "output folder (default out/<name>/validate)")
          ->type_name("DIR");
      sub->add_option("--N", options->sizes,
                      "population sizes, comma-separated (default: the scenario's validate.N)")
          ->type_name("N1,N2,...")
          ->delimiter(',')
          ->allow_extra_args(false);
      sub->add_option("--replicates", options->replicates,
                      "replicates per N (default: the scenario's validate.replicates)")
          ->type_name("R");
      sub->add_option("--threads", options->threads, "worker threads (default: all cores)")
          ->type_name("K");
      options->seed_option =
          sub->add_option("--seed", options->seed, "master seed (overrides agents.seed)")
              ->type_name("S");
      sub->add_option("--method", options->method,
                      "agent simulator (overrides agents.method; tau-leap steps by agents.tau)")
          ->type_name("exact|tau-leap")
          ->check(CLI::IsMember({"exact", "tau-leap"}));
      return [options, &global] { return run_validate(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
