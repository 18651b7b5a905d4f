// popsim check SCENARIO [--json]: the game analysis a user runs before simulating. Checks every
// section of the scenario (so that a scenario check accepts runs with every command), then
// prints a readable report, or with --json one JSON object (docs/outputs.md lists the keys).
// Writes no files.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/io/check_report.hpp"
#include "popsim/io/trajectory_csv.hpp"

namespace popsim::cli {
namespace {

std::string scale_name(const Protocol& protocol) {
  return protocol.scale_key();
}

std::string state_text(const Vector& x) {
  std::string text = "(";
  for (Index i = 0; i < x.size(); ++i) text += (i ? ", " : "") + format_number(x[i]);
  return text + ")";
}

std::string number_text(double value) {
  return std::isfinite(value) ? format_number(value) : "unbounded";
}

// How the game's strategies are the populations': shared by all, or one block each.
std::string game_coupling_text(const Problem& problem) {
  if (problem.population_count() == 1) return "";
  if (problem.coupling == Coupling::kShared)
    return fmt::format(" ({} populations of the game's {} strategies, paid at the aggregate state)",
                       problem.population_count(), problem.game.size());
  std::string sizes;
  for (int q = 0; q < problem.population_count(); ++q)
    sizes += (q ? " + " : "") + std::to_string(problem.size_of(q));
  return fmt::format(" ({} populations: {})", problem.population_count(), sizes);
}

std::string check_report(const Scenario& scenario, const ProblemAnalysis& analysis) {
  const GameAnalysis& a = analysis.game;
  const Protocol& protocol = scenario.populations.front().protocol;
  std::string out = fmt::format("popsim check: {} ({})\n", scenario.name, scenario.source);
  out += fmt::format("  game         {}, n = {}{}\n", scenario.game.kind(), a.n,
                     game_coupling_text(scenario));
  out += fmt::format("  protocol     {}, {} = {}\n", protocol.kind(), scale_name(protocol),
                     format_number(protocol.scale()));
  out += fmt::format(
      "  contractive  {} (largest eigenvalue of the symmetric part of DF on the "
      "tangent space: {}, {})\n",
      a.contractivity.contractive ? "yes" : "no", format_number(a.contractivity.eigenvalue),
      a.contractivity.exact ? "exact" : "sampled");
  out += fmt::format("  B            {} (max ||DF(x)||_2 over X_ext)\n", format_number(a.B));
  out += fmt::format("  Nash         {} equilibri{} ({}{}):\n", a.nash_equilibria.size(),
                     a.nash_equilibria.size() == 1 ? "um" : "a", a.nash_method,
                     a.nash_exhaustive ? ", all of them" : ", possibly not all");
  for (const Vector& x : a.nash_equilibria) out += "                 " + state_text(x) + "\n";
  out += fmt::format("  rho_max      {} ({}); the scenario's {} = {} is {}\n",
                     number_text(a.rho_max), a.rho_max_exact ? "exact" : "estimated",
                     scale_name(protocol), format_number(protocol.scale()),
                     a.rho_admissible ? "admissible" : "NOT admissible");
  out += fmt::format("  Algorithm 1  M = {}, d_max = {}\n",
                     a.algorithm1_applies ? format_number(a.M) : "n/a (needs smith)",
                     format_number(a.d_max));
  if (scenario.population_count() > 1)
    for (std::size_t q = 0; q < analysis.populations.size(); ++q) {
      const PopulationAnalysis& p = analysis.populations[q];
      const Protocol& own = scenario.populations[q].protocol;
      out += fmt::format(
          "  population   {}: n = {}, mass {}, {} {} = {}, B = {}, rho_max = {} ({}), "
          "Algorithm 1 M = {}, d_max = {}\n",
          p.name, p.n, format_number(p.mass), own.kind(), scale_name(own),
          format_number(own.scale()), format_number(p.B), number_text(p.rho_max),
          p.rho_admissible ? "admissible" : "NOT admissible",
          p.algorithm1_applies ? format_number(p.M) : "n/a", format_number(p.d_max));
    }
  for (const std::string& note : analysis_notes(scenario, a)) out += "  note: " + note + "\n";
  return out;
}

CommandRunner install_check(CLI::App& app, const GlobalOptions& global) {
  auto* sub =
      app.add_subcommand("check",
                         "game analysis: contractive?, Nash equilibria, B, largest admissible rho, "
                         "Algorithm 1 constants");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  sub->add_option("SCENARIO", *path, "scenario file (TOML)")->required();
  sub->add_flag("--json", *as_json, "print one JSON object (also with --quiet)");
  return [path, as_json, &global] {
    const Scenario scenario = load_for_command(*path, global, Uses::kEverything);
    const ProblemAnalysis analysis = analyze(scenario);
    if (*as_json)
      fmt::print("{}\n", check_json(scenario, analysis).dump(2));
    else if (!global.quiet)
      fmt::print("{}", check_report(scenario, analysis));
    return kSuccess;
  };
}

const RegisterCommand kRegisterCheck{Command{"check", 10, install_check}};

}  // namespace
}  // namespace popsim::cli
