// popsim validate SCENARIO [--out DIR] [--N 1000,10000,...] [--replicates R] [--threads K]
//                 [--seed S] [--resume] [--method exact|tau-leap]
// The agent simulation against the mean field: for each N, R replicates, the sup over the
// output grid of ||x_N(t) - x_mf(t)||_2, its mean and 95% interval, the error of the mean path,
// and the slope of log error against log N with its 95% interval, judged against the mean
// field's N^(-1/2) law (judge_validation): exit status 0 pass, 1 fail, 4 inconclusive (more
// replicates).
#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/memory_estimate.hpp"
#include "popsim/io/command_summaries.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/validation_csv.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/plan.hpp"
#include "popsim/validate/meanfield_check.hpp"
#include "popsim/validate/population_errors.hpp"

namespace popsim::cli {
namespace {

struct ValidateOptions : CommandOptions {
  std::vector<std::string> sizes;     // --N, read by whole_option
  std::optional<std::string> method;  // overrides agents.method
};

void print_table(const std::vector<ValidationRow>& rows, const ValidationVerdict& verdict) {
  fmt::print("{:>10} {:>10} {:>15} {:>15} {:>16}\n", "N", "replicates", "sup_error_mean",
             "sup_error_ci95", "mean_path_error");
  for (const ValidationRow& row : rows)
    fmt::print("{:>10} {:>10} {:>15.6g} {:>15.6g} {:>16.6g}\n", row.N, row.replicates,
               row.sup_error_mean, row.sup_error_ci95, row.mean_path_error);
  fmt::print(
      "slope of log error vs log N: {:.4f}, 95% interval [{:.4f}, {:.4f}] (the law: [{}, {}])\n",
      verdict.slope, verdict.slope_ci_low, verdict.slope_ci_high, SlopeRange{}.low,
      SlopeRange{}.high);
  std::string outcome(outcome_name(verdict.outcome));
  for (char& c : outcome) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  fmt::print("{}: {}\n", outcome, verdict.reason);
}

// What to run: the scenario once per size (through the loader, so that agents.N gets its
// checks), the replicates and threads.
struct ValidatePlan {
  Scenario base;
  std::vector<Count> sizes;
  std::vector<Scenario> scenarios;
  int replicates = 0;
  ThreadCount threads;
};

ValidatePlan make_plan(const ValidateOptions& options, const GlobalOptions& global) {
  ValidatePlan plan;
  std::vector<Override> extra = options.seed_override();
  if (options.method) extra.push_back({"agents.method", "\"" + *options.method + "\""});
  const ScenarioDocument document = document_for_command(options.scenario, global, extra);
  const ScenarioLimits limits = limits_for(global);
  plan.base = document.scenario(Uses::kMeanfield | Uses::kAgents | Uses::kValidation, limits);
  std::vector<Count> sizes = plan.base.validate.N;
  if (!options.sizes.empty()) {
    sizes.clear();
    for (const std::string& size : options.sizes)
      sizes.push_back(whole_option(size, "--N", 1, 1'000'000'000'000));
  }
  plan.sizes = validation_sizes(sizes, "--N");
  plan.replicates = options.replicate_count().value_or(plan.base.validate.replicates);
  check_validation_replicates(plan.replicates,
                              options.replicates ? "--replicates" : "validate.replicates");
  plan.threads = thread_count(options.threads, global.quiet);
  plan.scenarios = plan_validation(document, plan.sizes, limits);
  return plan;
}

// What decides the results of each size, for the checkpoint's plan.
nlohmann::ordered_json plan_ensembles(const ValidatePlan& plan) {
  nlohmann::ordered_json ensembles = nlohmann::ordered_json::array();
  for (const Scenario& scenario : plan.scenarios)
    ensembles.push_back({{"N", scenario.agents.N},
                         {"seed", scenario.agents.seed},
                         {"method", method_name(scenario.agents.method)},
                         {"replicates", plan.replicates}});
  return ensembles;
}

int run_validate(const ValidateOptions& options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const ValidatePlan plan = make_plan(options, global);
  std::vector<AgentRun> runs;
  for (const Scenario& scenario : plan.scenarios) runs.push_back(scenario.agent_run());
  check_agent_ensembles(runs);  // every input error before the checkpoint exists
  const std::vector<int> replicates(plan.sizes.size(), plan.replicates);
  const BatchMemory memory = batch_memory(runs, replicates, plan.threads.used);
  guard_memory("this validation", plan.base, memory.total(), memory.transit,
               options.sizes.empty() ? plan.base.origin.locate("validate.N")
                                     : InputLocation{"command line", 0, "--N"},
               global);
  const Trajectory meanfield = solve_meanfield(plan.base, plan.base.meanfield).path;
  const auto folder = output_folder(options.out, plan.base, "validate");
  BatchCheckpoint checkpoint(folder, "validate", plan_ensembles(plan), options, global);
  const std::optional<AgentEnsembles> run =
      checkpoint.run(runs, replicates, plan.threads.used, global.quiet);
  if (!run) return kInterrupted;
  if (!is_output_rank()) return kSuccess;  // rank 0 writes everything
  std::vector<ValidationRow> rows;
  for (std::size_t k = 0; k < plan.sizes.size(); ++k)
    rows.push_back(validation_row(plan.sizes[k], run->stores[k], meanfield));
  const ValidationVerdict verdict = judge_validation(rows);

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json summary =
      validation_summary_json(plan.base, rows, verdict, plan.threads, wall_s);
  if (plan.base.population_count() > 1) {
    const auto errors = population_errors(run->stores, meanfield, plan.base.layout());
    write_file_atomically(folder / "validation_populations.csv",
                          validation_populations_csv(plan.base, plan.sizes, errors));
    summary["populations"] = population_validation_json(plan.base, plan.sizes, errors);
  }
  write_file_atomically(folder / "validation.csv", validation_csv(rows));
  write_json_atomically(folder / "summary.json", summary);
  checkpoint.remove();
  if (!global.quiet) {
    print_table(rows, verdict);
    fmt::print("validate: {:.3f} s on {} thread{}; wrote {}\n", wall_s, plan.threads.used,
               plan.threads.used == 1 ? "" : "s", folder.string());
  }
  switch (verdict.outcome) {
    case VerdictOutcome::kPass:
      return kSuccess;
    case VerdictOutcome::kInconclusive:
      return kValidationInconclusive;
    default:
      return kValidationFailed;
  }
}

const RegisterCommand registration{Command{
    "validate", 50, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
      auto* sub = app.add_subcommand(
          "validate",
          "agents against the mean field: sup error ~ N^(-1/2)? (exit 1 if not, 4 if the "
          "replicates cannot tell)");
      auto options = std::make_shared<ValidateOptions>();
      add_command_options(sub, *options, "validate", OptionSet::batch,
                          "replicates per N (default: the scenario's validate.replicates)");
      sub->add_option("--N", options->sizes,
                      "population sizes, comma-separated (default: the scenario's validate.N)")
          ->type_name("N1,N2,...")
          ->delimiter(',')
          ->allow_extra_args(false);
      sub->add_option("--method", options->method,
                      "agent simulator (overrides agents.method; tau-leap steps by agents.tau)")
          ->type_name("exact|tau-leap")
          ->check(CLI::IsMember({"exact", "tau-leap"}));
      return [options, &global] { return run_validate(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
