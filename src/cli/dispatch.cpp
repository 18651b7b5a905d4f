// The popsim command line: builds the app from the registered commands, parses, runs the one
// chosen and maps errors to the exit statuses of the contract. Reentrant, so that `popsim run`
// can run the other commands exactly as a user would.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>

#include "command.hpp"
#include "popsim/core/durable_writes.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/core/version.hpp"

namespace popsim::cli {
namespace {

// CLI11's own errors in popsim's words: the prefix of every popsim error, then the usage line of
// the command being parsed and where its options are listed.
void print_usage_error(const CLI::App& app, const CLI::ParseError& error, const std::string& word) {
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == word) command = sub;
  const std::string name = command != nullptr ? "popsim " + word : "popsim";
  std::string usage = CLI::Formatter().make_usage(command != nullptr ? command : &app, name);
  if (!usage.empty() && usage.back() == '\n') usage.pop_back();
  fmt::print(stderr, "popsim: error: {}\n{}\n  ({} --help lists the options)\n", error.what(),
             usage, name);
}

}  // namespace

int run_popsim(int argc, const char* const* argv) {
  CLI::App app{
      "popsim: population games with transit delays -- exact agent simulation, the mean-field "
      "delay differential equation, and revision-rate tuning.",
      "popsim"};
  app.set_version_flag("--version", version());
  app.require_subcommand(1);
  app.fallthrough();  // --set, --quiet may follow the command name
  GlobalOptions global;
  app.add_option("--set", global.sets,
                 "override a scenario key, KEY=VALUE (repeatable); changing a kind drops the "
                 "file's keys that only the old kind uses")
      ->type_name("KEY=VALUE");
  app.add_option("--unset", global.unsets, "remove a key or section of the scenario (repeatable)")
      ->type_name("KEY");
  app.add_flag("--quiet", global.quiet, "print nothing but errors");
  bool no_sync = false;  // outputs renamed into place without an fsync first
  app.add_flag("--no-sync", no_sync,
               "write outputs without flushing each to the disk first (fsync, 1-30 ms a file): "
               "still whole or absent if popsim is killed, but a crash of the machine within "
               "seconds may lose them");
  app.add_flag("--force", global.force,
               "allow up to 10^8 output rows (time.horizon / time.output_step; default limit "
               "10^6), and runs whose estimated memory exceeds what is available");
  app.footer(
      "Exit status: 0 success; 1 a validation failed; 2 bad input or usage; 3 internal error; 4 a "
      "validation was inconclusive (more replicates); 130 interrupted.");

  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const Command& a, const Command& b) { return a.order < b.order; });
  // CLI11 would only say that a subcommand is required; name the word and the choices.
  std::vector<std::string> names;
  for (const Command& command : registry) names.push_back(command.name);
  const bool command_first = argc > 1 && argv[1][0] != '-';
  if (command_first && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    fmt::print(stderr, "popsim: error: unknown command '{}' (allowed: {}); see popsim --help\n",
               argv[1], fmt::join(names, ", "));
    return kBadInput;
  }
  // With the command word first, only that command's options are built: all of them took a
  // sizeable part of a small run's start (bench/RESULTS.md). Otherwise (`popsim --help`, global
  // options before the command) every command is there, to be listed or chosen.
  std::vector<std::pair<CLI::App*, CommandRunner>> runners;
  for (const Command& command : registry) {
    if (command_first && command.name != argv[1]) continue;
    CommandRunner runner = command.install(app, global);
    runners.emplace_back(app.get_subcommand(command.name), std::move(runner));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_usage_error(app, e, argc > 1 ? argv[1] : "");
    return kBadInput;
  }

  if (no_sync) set_durable_writes(false);  // for the rest of the process
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const Interrupted&) {
    fmt::print(stderr, "popsim: interrupted; no partial output was written\n");
    return kInterrupted;
  } catch (const InputError& e) {
    fmt::print(stderr, "popsim: error: {}\n", e.what());
    return kBadInput;
  } catch (const RuntimeFailure& e) {
    fmt::print(stderr, "popsim: failed: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "popsim: internal error: {}\n", e.what());
    return kInternalError;
  }
  return kBadInput;
}

}  // namespace popsim::cli
