#include "command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <set>

#include "popsim/core/error.hpp"
#include "popsim/core/file_bytes.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/core/system_memory.hpp"
#include "popsim/core/version.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/scenario/number_text.hpp"

extern char** environ;

namespace popsim::cli {

std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}

std::vector<Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& entry : sets) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0)
      throw InputError(InputLocation{"command line", 0, "--set"},
                       "expected KEY=VALUE (e.g. --set agents.N=1000), got '" + entry + "'");
    overrides.push_back({entry.substr(0, equals), entry.substr(equals + 1)});
  }
  return overrides;
}

ScenarioDocument document_for_command(const std::string& path, const GlobalOptions& global,
                                      const std::vector<Override>& extra) {
  std::vector<Override> overrides = parse_overrides(global.sets);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  ScenarioDocument document = ScenarioDocument::from_file(path);
  document.unset(global.unsets);
  document.set(overrides);
  print_notes(document.notes(), global);
  return document;
}

void print_notes(const std::vector<std::string>& notes, const GlobalOptions& global) {
  static std::set<std::string> printed;
  if (global.quiet || !is_output_rank()) return;
  for (const std::string& note : notes)
    if (printed.insert(note).second) fmt::print(stderr, "popsim: note: {}\n", note);
}

ScenarioLimits limits_for(const GlobalOptions& global) {
  return global.force ? ScenarioLimits::forced() : ScenarioLimits{};
}

Scenario load_for_command(const std::string& path, const GlobalOptions& global, Uses uses,
                          const std::vector<Override>& extra) {
  return document_for_command(path, global, extra).scenario(uses, limits_for(global));
}

int run_program(const std::vector<std::string>& words) {
  std::vector<std::string> copy = words;  // posix_spawn takes char* const*
  std::vector<char*> argv;
  for (std::string& word : copy) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);  // our own output first, then the child's
  pid_t child = 0;
  if (::posix_spawn(&child, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string plotting_script(const std::string& name, const char* override_variable) {
  if (const char* path = std::getenv(override_variable)) return path;
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path here = program.parent_path();
  const std::filesystem::path tools = std::filesystem::path("share") / "popsim" / "tools" / name;
  std::vector<std::filesystem::path> candidates = {here.parent_path() / tools, here / tools};
  for (const auto& candidate : candidates)
    if (!ec && std::filesystem::is_regular_file(candidate)) return candidate.string();
  throw RuntimeFailure(fmt::format(
      "the plotting script {} is not installed next to this program (looked for {} and {}); set "
      "{} to its path",
      name, candidates[0].string(), candidates[1].string(), override_variable));
}

std::filesystem::path output_folder(const std::optional<std::string>& out, const Scenario& scenario,
                                    const std::string& command) {
  if (out) return *out;
  return std::filesystem::path("out") / scenario.name / command;
}

long long whole_option(const std::string& text, const std::string& option, long long low,
                       long long high) {
  const std::optional<long long> value = parse_whole_number(text);
  if (!value || *value < low || *value > high) {
    const std::string range = high == std::numeric_limits<long long>::max()
                                  ? fmt::format(">= {}", low)
                                  : fmt::format("in {}..{}", low, high);
    throw InputError(InputLocation{"command line", 0, option},
                     fmt::format("expected a whole number {} (written as in a scenario file: "
                                 "1000, 1_000 or 1e3), got '{}'",
                                 range, text));
  }
  return *value;
}

ThreadCount thread_count(const std::optional<std::string>& option, bool quiet) {
  const int cores = default_threads();
  const ThreadCount count = threads_for(
      option ? static_cast<int>(whole_option(*option, "--threads", 1, 1024)) : cores, "--threads");
  static bool noted = false;  // `popsim run` asks once per part
  if (count.used < count.requested && !noted && !quiet && is_output_rank()) {
    noted = true;
    fmt::print(stderr,
               "popsim: note: --threads {} asks for more threads than the {} core{} this process "
               "may use; running {} (the results do not depend on it)\n",
               count.requested, cores, cores == 1 ? "" : "s", count.used);
  }
  return count;
}

void guard_memory(const std::string& command, const Scenario& scenario, double total,
                  double transit, const InputLocation& where, const GlobalOptions& global) {
  if (global.force) return;
  const std::optional<std::uint64_t> available = available_memory_bytes();
  if (!available || total <= static_cast<double>(*available)) return;
  std::vector<std::string> remedies;
  if (scenario.agents.method == AgentMethod::kExact)
    remedies.emplace_back("agents.method = \"tau-leap\" (its memory does not grow with N)");
  remedies.emplace_back(transit >= 0.5 * total ? "fewer agents"
                                               : "fewer replicates or a larger time.output_step");
  remedies.emplace_back("--force to run anyway");
  throw InputError(
      where, fmt::format("{} would need an estimated {} ({} of it for the agents in "
                         "transit), more than the {} available; use {}",
                         command, byte_text(total), byte_text(transit),
                         byte_text(static_cast<double>(*available)), fmt::join(remedies, ", or ")));
}

void add_sweep_metric_options(CLI::App* sub, SweepMetricFlags& flags) {
  sub->add_option("--tail", flags.tail,
                  "sweeps: the late-time window of tail_amplitude, as a fraction of the horizon "
                  "(default 0.25)")
      ->type_name("F");
  sub->add_option("--near", flags.near,
                  "sweeps: the equilibrium neighbourhood of t_reach, distance and share in "
                  "transit (default 0.01,0.001, as tune-bench)")
      ->type_name("D,T");
}

SweepMetricOptions sweep_metric_options(const SweepMetricFlags& flags, bool sweeping) {
  const auto fail = [](const char* option, const std::string& what) {
    throw InputError(InputLocation{"command line", 0, option}, what);
  };
  if (!sweeping && (flags.tail || flags.near))
    fail(flags.tail ? "--tail" : "--near", "applies to sweeps only (give --sweep KEY=V1,V2,...)");
  SweepMetricOptions options;
  if (flags.tail) {
    const std::optional<double> tail = parse_real_number(*flags.tail);
    if (!tail || !(*tail > 0.0 && *tail <= 1.0))
      fail("--tail", fmt::format("expected a number in (0, 1], the fraction of the horizon at its "
                                 "end (written as in a scenario file: 0.25 or 2.5e-1), got '{}'",
                                 *flags.tail));
    options.tail = *tail;
  }
  if (flags.near) {
    const std::size_t comma = flags.near->find(',');
    const std::optional<double> distance =
        comma == std::string::npos ? std::nullopt : parse_real_number(flags.near->substr(0, comma));
    const std::optional<double> transit = comma == std::string::npos
                                              ? std::nullopt
                                              : parse_real_number(flags.near->substr(comma + 1));
    if (!distance || !transit || !(*distance > 0.0 && *transit > 0.0))
      fail("--near", fmt::format("expected D,T, two numbers > 0: the distance to the nearest "
                                 "equilibrium and the share in transit (e.g. 0.01,0.001), got '{}'",
                                 *flags.near));
    options.near = {*distance, *transit};
  }
  return options;
}

CLI::Validator non_empty_folder() {
  return CLI::Validator(
      [](const std::string& folder) -> std::string {
        return folder.empty() ? "an empty output folder would write into the current folder; "
                                "name one (e.g. --out results)"
                              : "";
      },
      "DIR");
}

std::vector<Override> CommandOptions::seed_override() const {
  if (!seed) return {};
  constexpr long long kLargest = std::numeric_limits<long long>::max();
  return {{"agents.seed", std::to_string(whole_option(*seed, "--seed", 0, kLargest))}};
}

std::optional<int> CommandOptions::replicate_count(int low) const {
  if (!replicates) return std::nullopt;
  return static_cast<int>(whole_option(*replicates, "--replicates", low, 10'000'000));
}

void add_command_options(CLI::App* sub, CommandOptions& options, const std::string& command,
                         OptionSet set, const std::string& replicates_help) {
  const bool batch = set == OptionSet::batch;
  sub->add_option("SCENARIO", options.scenario, "scenario file (TOML)")->required();
  sub->add_option("--out", options.out, "output folder (default out/<name>/" + command + ")")
      ->type_name("DIR")
      ->check(non_empty_folder());
  if (batch) {
    sub->add_option("--replicates", options.replicates, replicates_help)->type_name("R");
    sub->add_option("--threads", options.threads,
                    "worker threads (per MPI rank; default: all cores)")
        ->type_name("K");
  }
  sub->add_option("--seed", options.seed,
                  std::string(batch ? "master" : "random") + " seed (overrides agents.seed)")
      ->type_name("S");
  if (batch)
    sub->add_flag("--resume", options.resume,
                  "continue an interrupted run from DIR/.checkpoint (the same command and "
                  "options; only the missing replicates run)");
}

namespace {
std::string file_hash(const std::string& path) {
  return fmt::format("{:016x}", fnv1a64(read_file_bytes(path).value_or("")));
}
}  // namespace

BatchCheckpoint::BatchCheckpoint(const std::filesystem::path& folder, const std::string& command,
                                 nlohmann::ordered_json ensembles, const CommandOptions& options,
                                 const GlobalOptions& global)
    : command_(command) {
  if (!is_output_rank()) return;
  nlohmann::ordered_json plan;
  plan["command"] = command;
  plan["version"] = version();
  plan["scenario_file_fnv1a"] = file_hash(options.scenario);
  plan["set"] = global.sets;
  if (!global.unsets.empty()) plan["unset"] = global.unsets;  // absent before --unset existed
  plan["ensembles"] = std::move(ensembles);
  log_ = std::make_unique<CheckpointLog>(folder, plan, options.resume);
  if (log_->resumed_records() > 0 && !global.quiet)
    fmt::print(stderr, "{}: resuming from {} ({} finished replicate{}{})\n", command,
               log_->folder().string(), log_->resumed_records(),
               log_->resumed_records() == 1 ? "" : "s",
               log_->dropped_damaged_tail() ? "; a damaged last record was dropped" : "");
}

BatchOptions BatchCheckpoint::batch_options(Progress* progress) {
  BatchOptions options;
  options.progress = progress;
  if (log_) {
    options.finished = log_->take_finished();
    options.on_finished = [log = log_.get()](const ReplicateRecord& record) {
      log->append(record);
    };
  }
  return options;
}

void BatchCheckpoint::remove() {
  if (log_) log_->remove();
}

std::optional<AgentEnsembles> BatchCheckpoint::run(const std::vector<AgentRun>& runs,
                                                   const std::vector<int>& replicates, int threads,
                                                   bool quiet) {
  long total = 0;
  for (int r : replicates) total += r;
  const auto progress = Progress::on_terminal(quiet || !is_output_rank(), command_, total);
  try {
    AgentEnsembles run =
        run_agent_ensembles(runs, replicates, threads, batch_options(progress.get()));
    if (progress) progress->finish();
    return run;
  } catch (const Interrupted&) {
    if (progress) progress->finish();
    print_interrupted();
    return std::nullopt;
  }
}

void BatchCheckpoint::print_interrupted() const {
  if (log_)
    fmt::print(stderr,
               "popsim: interrupted; {} finished replicate{} kept in {}: run the same command "
               "with --resume to continue\n",
               log_->resumed_records() + log_->records_written(),
               log_->resumed_records() + log_->records_written() == 1 ? " is" : "s are",
               log_->folder().string());
}

int run_popsim(const std::vector<std::string>& words) {
  std::vector<const char*> argv;
  for (const std::string& word : words) argv.push_back(word.c_str());
  argv.push_back(nullptr);
  return run_popsim(static_cast<int>(words.size()), argv.data());
}

}  // namespace popsim::cli
