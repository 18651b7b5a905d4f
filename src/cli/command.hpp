// How the popsim program is put together: each command lives in its own cmd_*.cpp and
// registers itself here; main.cpp only parses, dispatches and maps errors to exit statuses.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "popsim/io/scenario.hpp"

namespace popsim::cli {

// Exit statuses of the contract (INTERFACE.md).
inline constexpr int kSuccess = 0;
inline constexpr int kValidationFailed = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kInterrupted = 130;

// Options every command takes.
struct GlobalOptions {
  std::vector<std::string> sets;  // --set KEY=VALUE, repeatable
  bool quiet = false;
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

// Loads the scenario with the --set overrides applied, then `extra` (which wins).
Scenario load_for_command(const std::string& path, const GlobalOptions& global,
                          const std::vector<Override>& extra = {});

// DIR defaults to out/<name>/<command>.
std::filesystem::path output_folder(const std::optional<std::string>& out, const Scenario& scenario,
                                    const std::string& command);

}  // namespace popsim::cli
