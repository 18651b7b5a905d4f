// popsim tune-bench BENCH.toml [--out DIR] [--threads K] [--no-figures] [--format F]: every
// policy of the bench file on every game, in the mean field and as an ensemble of agents.
// Writes DIR/tune_bench.csv, tune_bench.md, summary.json, curves.csv, then the figure
// DIR/tune_bench.<format> with tools/plot_tune_bench.py (docs/tuning.md).
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/core/atomic_file.hpp"
#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/io/bench_report.hpp"
#include "popsim/io/bench_summary.hpp"
#include "popsim/io/summary.hpp"
#include "popsim/scenario/bench_file.hpp"
#include "popsim/tuning/bench_run.hpp"

namespace popsim::cli {
namespace {

struct TuneBenchOptions {
  std::string bench;
  std::optional<std::string> out;
  std::optional<std::string> threads;
  std::string format = "png";
  bool figures = true;
};

// Draws the figure; false when the plotting program could not run or failed.
bool draw_figure(const std::filesystem::path& dir, const std::string& format, bool quiet) {
  std::vector<std::string> words = {"/usr/bin/python3",
                                    plotting_script("plot_tune_bench.py", "POPSIM_PLOT_TUNE_BENCH"),
                                    dir.string(), "--format", format};
  if (quiet) words.push_back("--quiet");
  return run_program(words) == 0;
}

int run_tune_bench(const TuneBenchOptions& options, const GlobalOptions& global) {
  if (!global.sets.empty())
    throw InputError(InputLocation{"command line", 0, "--set"},
                     "tune-bench takes its settings from the bench file, not from --set");
  const auto start = std::chrono::steady_clock::now();
  BenchSpec spec = load_bench(options.bench);  // run_bench sets the fixed-oracle rates
  const ThreadCount threads = thread_count(options.threads, global.quiet);
  const std::filesystem::path dir = options.out
                                        ? std::filesystem::path(*options.out)
                                        : std::filesystem::path("out") / spec.name / "tune-bench";
  const long total =
      spec.agents.enabled ? static_cast<long>(spec.cases.size()) * spec.agents.replicates : 0;
  const auto progress = Progress::on_terminal(global.quiet, "tune-bench agents", total);
  const BenchResults results = run_bench(spec, threads.used, progress.get());
  if (progress) progress->finish();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(dir / "tune_bench.csv", bench_csv(spec, results));
  write_file_atomically(dir / "tune_bench.md", bench_markdown(spec, results));
  write_file_atomically(dir / "curves.csv", bench_curves_csv(spec, results));
  const nlohmann::ordered_json summary = bench_summary_json(spec, results, threads, wall_s);
  write_json_atomically(dir / "summary.json", summary);
  if (options.figures && !draw_figure(dir, options.format, global.quiet))
    throw RuntimeFailure(fmt::format(
        "the figure could not be drawn (tools/plot_tune_bench.py {}); the tables are complete",
        dir.string()));
  if (!global.quiet) {
    fmt::print("{}", bench_markdown(spec, results));
    fmt::print("tune-bench: {} cases in {:.1f} s -> {}\n", spec.cases.size(), wall_s, dir.string());
  }
  return kSuccess;
}

const RegisterCommand registration{Command{
    "tune-bench", 70, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
      auto options = std::make_shared<TuneBenchOptions>();
      CLI::App* sub = app.add_subcommand(
          "tune-bench",
          "compare rate policies on a set of games (mean field and agents): time to reach the "
          "equilibria, travel on the way, final lambda");
      sub->add_option("BENCH", options->bench, "bench file (TOML), see docs/tuning.md")->required();
      sub->add_option("--out", options->out, "output folder (default out/<name>/tune-bench)")
          ->type_name("DIR")
          ->check(non_empty_folder());
      sub->add_option("--threads", options->threads, "threads (default: all cores)")
          ->type_name("K");
      sub->add_option("--format", options->format, "figure format")
          ->check(CLI::IsMember({"png", "pdf", "svg"}));
      sub->add_flag("!--no-figures", options->figures, "skip the figure");
      return [options, &global] { return run_tune_bench(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
