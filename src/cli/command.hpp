// How the popsim program is put together: each command lives in its own cmd_*.cpp and
// registers itself here; main.cpp only parses, dispatches and maps errors to exit statuses.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/checkpoint.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/scenario/check.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/tuning/sweep_metrics.hpp"

namespace popsim::cli {

// Exit statuses (README.md, "Commands").
inline constexpr int kSuccess = 0;
inline constexpr int kValidationFailed = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kInternalError = 3;
inline constexpr int kValidationInconclusive = 4;  // too few replicates to decide
inline constexpr int kInterrupted = 130;

// Options every command takes.
struct GlobalOptions {
  std::vector<std::string> sets;    // --set KEY=VALUE, repeatable
  std::vector<std::string> unsets;  // --unset KEY, repeatable; applied before the --set values
  bool quiet = false;
  bool force = false;  // --force: lift the limits of ScenarioLimits and the memory guard
};

using CommandRunner = std::function<int()>;

struct Command {
  std::string name;
  int order;  // position in --help
  // Adds the subcommand to `app` and returns what to run when it is the one chosen.
  std::function<CommandRunner(CLI::App& app, const GlobalOptions& global)> install;
};

std::vector<Command>& command_registry();

// The whole command line: parse argv, run the chosen command, return its exit status.
int run_popsim(int argc, const char* const* argv);
// The same from a list of words (argv[0] included), for commands that run other commands.
int run_popsim(const std::vector<std::string>& words);

struct RegisterCommand {
  explicit RegisterCommand(Command command) { command_registry().push_back(std::move(command)); }
};

// Parses --set KEY=VALUE entries (and extra overrides such as --seed) into overrides;
// throws InputError naming the option when one has no '='.
std::vector<Override> parse_overrides(const std::vector<std::string>& sets);

// Prints each note once per process ("popsim: note: ..." on stderr), not with --quiet and not on
// MPI ranks other than 0: `popsim run` loads the scenario once per part.
void print_notes(const std::vector<std::string>& notes, const GlobalOptions& global);

// The scenario file as a document with the --unset keys removed, the --set overrides applied,
// then `extra` (which wins); the notes of kind changes are printed.
ScenarioDocument document_for_command(const std::string& path, const GlobalOptions& global,
                                      const std::vector<Override>& extra = {});
// The limits of the scenario checks (--force lifts them).
ScenarioLimits limits_for(const GlobalOptions& global);
// The document's scenario, checked for what the command uses.
Scenario load_for_command(const std::string& path, const GlobalOptions& global, Uses uses,
                          const std::vector<Override>& extra = {});

// Runs a program (words[0] an absolute path) without a shell, so no quoting problems, and
// waits for it: its exit status, or -1 when it could not start or did not exit normally.
int run_program(const std::vector<std::string>& words);

// A plotting script of share/popsim/tools/ (plot.py, plot_tune_bench.py): the path in the
// environment variable `override_variable` when set, else the one next to this program
// (PREFIX/share/popsim/tools/ when installed in PREFIX/bin, build/share/popsim/tools/ in a build
// folder). Throws RuntimeFailure naming where it looked when there is none.
std::string plotting_script(const std::string& name, const char* override_variable);

// DIR defaults to out/<name>/<command>.
std::filesystem::path output_folder(const std::optional<std::string>& out, const Scenario& scenario,
                                    const std::string& command);

// A whole number given to `option` (read as a scenario file reads numbers: 1000, 1_000, 1e3),
// within [low, high]; throws InputError naming the option and the range otherwise.
long long whole_option(const std::string& text, const std::string& option, long long low,
                       long long high);

// --threads (default: every core), checked; more than there are cores are cut down to the cores,
// with a note on stderr once per process (not with `quiet`, nor on MPI ranks other than 0).
ThreadCount thread_count(const std::optional<std::string>& option, bool quiet);

// Refuses a run whose estimated peak memory (`total` bytes, `transit` of them for the agents in
// transit) exceeds what the machine has available (core/system_memory.hpp), unless --force:
// InputError at `where` (the key that sets the size), saying the estimate and what would shrink
// it, agents.method = "tau-leap" first for an exact run.
void guard_memory(const std::string& command, const Scenario& scenario, double total,
                  double transit, const InputLocation& where, const GlobalOptions& global);

// --tail F and --near D,T of the sweeps (ensemble, meanfield), as typed: the options of the
// sweep metrics (tuning/sweep_metrics.hpp).
struct SweepMetricFlags {
  std::optional<std::string> tail;
  std::optional<std::string> near;
};
void add_sweep_metric_options(CLI::App* sub, SweepMetricFlags& flags);
// Read as a scenario file reads numbers and checked: tail in (0, 1], near two numbers > 0;
// either without --sweep is a usage error.
SweepMetricOptions sweep_metric_options(const SweepMetricFlags& flags, bool sweeping);

// CLI11 validator for --out: an empty folder would write into the current one.
CLI::Validator non_empty_folder();

// The options of the commands that simulate agents: SCENARIO, --out and --seed (simulate), plus
// --replicates, --threads and --resume for the batch commands (ensemble, validate). Numbers are
// kept as typed and read by whole_option, so that they take the forms scenario files take.
struct CommandOptions {
  std::string scenario;
  std::optional<std::string> out;
  std::optional<std::string> seed;
  std::optional<std::string> replicates;
  std::optional<std::string> threads;
  bool resume = false;

  // {agents.seed = S} when --seed was given, else nothing: the override --seed stands for.
  std::vector<Override> seed_override() const;
  // --replicates, checked (at least `low`), when given.
  std::optional<int> replicate_count(int low = 1) const;
};

enum class OptionSet { single_run, batch };

// Adds the options above to `sub`; `command` names the default output folder in the help.
void add_command_options(CLI::App* sub, CommandOptions& options, const std::string& command,
                         OptionSet set, const std::string& replicates_help = "");

// A batch command's checkpoint (checkpoint.hpp), on the output rank only: opened before the
// replicates run, fed as they finish, removed once the final files are written. `ensembles`
// describes what the command runs (seeds, replicates, sizes, sweep points); the scenario
// file's bytes and the --set list are added here, and together they are the plan.
class BatchCheckpoint {
 public:
  BatchCheckpoint(const std::filesystem::path& folder, const std::string& command,
                  nlohmann::ordered_json ensembles, const CommandOptions& options,
                  const GlobalOptions& global);

  // run_agent_ensembles with the finished replicates kept, new ones appended, and a progress
  // bar (rank 0, on a terminal, not --quiet). nullopt after SIGINT/SIGTERM: the message on
  // how to resume is printed, and the command returns kInterrupted. Under MPI the stores are
  // complete on rank 0 only.
  std::optional<AgentEnsembles> run(const std::vector<AgentRun>& runs,
                                    const std::vector<int>& replicates, int threads, bool quiet);
  // After the final files are written.
  void remove();

 private:
  BatchOptions batch_options(Progress* progress);
  void print_interrupted() const;

  std::unique_ptr<CheckpointLog> log_;
  std::string command_;
};

}  // namespace popsim::cli
