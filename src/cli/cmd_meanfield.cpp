// popsim meanfield SCENARIO [--out DIR]: the mean-field delay differential equation on the
// scenario's output grid. Writes DIR/trajectory.csv and DIR/summary.json (docs/outputs.md).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim::cli {
namespace {

nlohmann::ordered_json meanfield_summary(const Scenario& scenario, const MeanfieldResult& result,
                                         const QuantityContext& context, double wall_s) {
  nlohmann::ordered_json json = summary_header("meanfield", scenario, wall_s);
  json["steps"] = result.steps;
  json["lambda_updates"] = rate_updates_json(result.lambda_updates);
  json["final"] = final_row_json(result.path, context);
  const MeanfieldOptions options = meanfield_options(scenario, scenario.meanfield);
  json["method"] = {{"scheme", "rk4 method of steps, conservative flux history"},
                    {"step", options.step},
                    {"output_step", options.output_step},
                    {"horizon", options.horizon},
                    {"steps_redone_at_kinks", result.stats.rejected},
                    {"kinks", result.stats.kinks}};
  return json;
}

CommandRunner install_meanfield(CLI::App& app, const GlobalOptions& global) {
  auto* sub = app.add_subcommand("meanfield", "the mean-field delay differential equation");
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::optional<std::string>>();
  sub->add_option("SCENARIO", *path, "scenario file (TOML)")->required();
  sub->add_option("--out", *out, "output folder (default out/<name>/meanfield)");
  return [path, out, &global] {
    const auto start = std::chrono::steady_clock::now();
    const Scenario scenario = load_for_command(*path, global, Uses::kMeanfield);
    const MeanfieldResult result = solve_meanfield(scenario, scenario.meanfield);
    const PathQuantities quantities(scenario);
    const QuantityContext context = quantities.context();
    const std::string csv = trajectory_csv(result.path, context);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::filesystem::path folder = output_folder(*out, scenario, "meanfield");
    write_file_atomically(folder / "trajectory.csv", csv);
    write_json_atomically(folder / "summary.json",
                          meanfield_summary(scenario, result, context, wall_s));
    if (!global.quiet)
      fmt::print("popsim meanfield: {} rows, {} steps, {} rate update(s) -> {}\n",
                 result.path.rows(), result.steps, result.lambda_updates.size() - 1,
                 folder.string());
    return kSuccess;
  };
}

const RegisterCommand kRegisterMeanfield{Command{"meanfield", 20, install_meanfield}};

}  // namespace
}  // namespace popsim::cli
