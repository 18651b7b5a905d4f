// popsim meanfield SCENARIO [--out DIR]: the mean-field delay differential equation on the
// scenario's output grid. Writes DIR/trajectory.csv and DIR/summary.json (docs/outputs.md).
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
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim::cli {
namespace {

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
                          meanfield_summary_json(scenario, result, context, wall_s));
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
