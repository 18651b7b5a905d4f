#include "command.hpp"

#include "popsim/core/error.hpp"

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

Scenario load_for_command(const std::string& path, const GlobalOptions& global,
                          const std::vector<Override>& extra) {
  std::vector<Override> overrides = parse_overrides(global.sets);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return load_scenario(path, overrides);
}

std::filesystem::path output_folder(const std::optional<std::string>& out, const Scenario& scenario,
                                    const std::string& command) {
  if (out) return *out;
  return std::filesystem::path("out") / scenario.name / command;
}

int run_popsim(const std::vector<std::string>& words) {
  std::vector<const char*> argv;
  for (const std::string& word : words) argv.push_back(word.c_str());
  argv.push_back(nullptr);
  return run_popsim(static_cast<int>(words.size()), argv.data());
}

}  // namespace popsim::cli
