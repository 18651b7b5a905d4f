// popsim run SCENARIO [--out DIR] [--threads K] [--seed S] [--format png|pdf|svg] [--no-figures]
// Everything the scenario asks for, each part in its own subfolder of DIR, then the figures:
//   DIR/meanfield/            always
//   DIR/ensemble/             when the scenario has an [ensemble] section, with
//   DIR/ensemble/replicate0/  replicate 0 on its own (the same stream), for the simplex plot
//   DIR/validate/             when the scenario has a [validate] section
//   DIR/figures/              plot.py run DIR (share/popsim/tools/plot.py next to the program)
// Each part runs exactly as the command of the same name would, so their outputs are the same.
// The ensemble and validation parts run with --resume: a run that was interrupted (SIGINT, a
// killed job) continues from their checkpoints when started again, to the same bytes; a
// checkpoint of a different plan is refused with a message saying which folder to delete.
// A part that finished (DIR/.run/<part>.json matches) is not run again. Under mpirun the ranks
// share the ensemble and the validation; rank 0 alone runs the rest and writes.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/core/error.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/memory_estimate.hpp"
#include "run_stages.hpp"

namespace popsim::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::string> out;
  std::optional<std::string> threads;  // passed on as typed: the parts read them
  std::optional<std::string> seed;
  std::string format = "png";
  bool figures = true;
};

// Runs the parts as the commands of the same name, each once: a part whose stage record
// (run_stages.hpp) matches is skipped. Under MPI every rank takes part in the batch parts
// (ensemble, validate), which share their replicates; rank 0 alone runs the serial ones (the
// mean field, replicate 0) and writes, and every rank learns from rank 0 what was done and
// with which exit status, so that all of them go on, or stop, alike.
class PartRunner {
 public:
  PartRunner(const RunOptions& options, const GlobalOptions& global,
             const std::filesystem::path& dir)
      : stages_(dir, options.scenario), quiet_(global.quiet) {
    for (const std::string& key : global.unsets) common_.insert(common_.end(), {"--unset", key});
    for (const std::string& set : global.sets) common_.insert(common_.end(), {"--set", set});
    if (global.quiet) common_.push_back("--quiet");
    if (global.force) common_.push_back("--force");
    if (options.seed) seed_ = {"--seed", *options.seed};
    if (options.threads) threads_ = {"--threads", *options.threads};
    scenario_ = options.scenario;
  }

  enum class Kind { serial, batch };

  // popsim COMMAND SCENARIO --out DIR [--seed S] [--threads K --resume] [--set ...] [--quiet]
  // Seeded parts take --seed; batch parts take --threads and --resume. `part` names the stage.
  int run(const std::string& part, const std::string& command, const std::filesystem::path& out,
          bool seeded, Kind kind) const {
    std::vector<std::string> words = {"popsim", command, scenario_, "--out", out.string()};
    if (seeded) words.insert(words.end(), seed_.begin(), seed_.end());
    if (kind == Kind::batch) {
      words.insert(words.end(), threads_.begin(), threads_.end());
      words.push_back("--resume");
    }
    words.insert(words.end(), common_.begin(), common_.end());
    constexpr int kNotDone = -1;
    std::optional<int> done;
    if (is_output_rank()) done = stages_.finished(part, words, out);
    const int recorded = value_of_output_rank(done.value_or(kNotDone));
    if (recorded != kNotDone) {
      if (!quiet_ && is_output_rank())
        fmt::print("run: {} is done ({}), not run again\n", part, out.string());
      return recorded;
    }
    int status = kind == Kind::batch || is_output_rank() ? run_popsim(words) : kSuccess;
    status = value_of_output_rank(status);  // batch parts judge and write on rank 0 only
    const bool finished =
        status == kSuccess || status == kValidationFailed || status == kValidationInconclusive;
    if (finished && is_output_rank()) stages_.record(part, words, out, status);
    return status;
  }

 private:
  StageRecords stages_;
  bool quiet_;
  std::string scenario_;
  std::vector<std::string> common_, seed_, threads_;
};

// The memory guard of the ensemble and validation parts, before any folder is made (each part
// checks again when it runs).
void guard_parts(const Scenario& scenario, int threads, const GlobalOptions& global) {
  if (scenario.ensemble.present) {
    const BatchMemory memory =
        batch_memory({scenario.agent_run()}, {scenario.ensemble.replicates}, threads);
    guard_memory("this ensemble", scenario, memory.total(), memory.transit,
                 scenario.origin.locate("agents.N"), global);
  }
  if (scenario.validate.present) {
    std::vector<AgentRun> runs;
    for (Count N : scenario.validate.N) {
      runs.push_back(scenario.agent_run());
      runs.back().agents.N = N;
    }
    const std::vector<int> replicates(runs.size(), scenario.validate.replicates);
    const BatchMemory memory = batch_memory(runs, replicates, threads);
    guard_memory("this validation", scenario, memory.total(), memory.transit,
                 scenario.origin.locate("validate.N"), global);
  }
}

int run_all(const RunOptions& options, const GlobalOptions& global) {
  CommandOptions seeded;
  seeded.seed = options.seed;
  const std::vector<Override> extra = seeded.seed_override();
  // Checked before any part runs.
  const int threads = thread_count(options.threads, true).used;
  // Load once up front: a bad scenario stops here, before any folder is made.
  const Scenario scenario = document_for_command(options.scenario, global, extra).read();
  require_valid(scenario, uses_of_run(scenario), limits_for(global));
  guard_parts(scenario, threads, global);
  const std::filesystem::path dir = output_folder(options.out, scenario, "run");
  const PartRunner parts(options, global, dir);
  using Kind = PartRunner::Kind;
  int status = parts.run("meanfield", "meanfield", dir / "meanfield", false, Kind::serial);
  if (status != kSuccess) return status;
  if (scenario.ensemble.present) {
    if ((status = parts.run("ensemble", "ensemble", dir / "ensemble", true, Kind::batch)) !=
        kSuccess)
      return status;
    const auto replicate0 = dir / "ensemble" / "replicate0";
    if ((status = parts.run("replicate0", "simulate", replicate0, true, Kind::serial)) != kSuccess)
      return status;
  }
  int verdict = kSuccess;
  if (scenario.validate.present) {
    verdict = parts.run("validate", "validate", dir / "validate", true, Kind::batch);
    if (verdict != kSuccess && verdict != kValidationFailed && verdict != kValidationInconclusive)
      return verdict;
  }
  if (options.figures) {
    int drawn = 0;
    if (is_output_rank()) {
      std::vector<std::string> words = {"/usr/bin/python3",
                                        plotting_script("plot.py", "POPSIM_PLOT"),
                                        "run",
                                        dir.string(),
                                        "--format",
                                        options.format};
      if (global.quiet) words.push_back("--quiet");
      drawn = run_program(words);
    }
    if (value_of_output_rank(drawn) != 0)
      throw RuntimeFailure(
          fmt::format("the figures could not be drawn (tools/plot.py run {}); "
                      "the results themselves are complete in {}",
                      dir.string(), dir.string()));
  }
  if (!global.quiet && is_output_rank()) fmt::print("run: wrote {}\n", dir.string());
  return verdict;
}

const RegisterCommand registration{Command{
    "run", 60, [](CLI::App& app, const GlobalOptions& global) -> CommandRunner {
      auto options = std::make_shared<RunOptions>();
      CLI::App* sub = app.add_subcommand(
          "run",
          "everything the scenario asks for (mean field; ensemble and validation when it has "
          "[ensemble] / [validate] sections), then the figures");
      sub->add_option("SCENARIO", options->scenario, "scenario file (TOML)")->required();
      sub->add_option("--out", options->out, "output folder (default out/<name>/run)")
          ->type_name("DIR")
          ->check(non_empty_folder());
      sub->add_option("--threads", options->threads, "threads for ensemble and validation")
          ->type_name("K");
      sub->add_option("--seed", options->seed, "override agents.seed")->type_name("S");
      sub->add_option("--format", options->format, "figure format")
          ->check(CLI::IsMember({"png", "pdf", "svg"}));
      sub->add_flag("!--no-figures", options->figures, "skip the figures");
      return [options, &global] { return run_all(*options, global); };
    }}};

}  // namespace
}  // namespace popsim::cli
