// popsim check SCENARIO [--json] [--sweep KEY=V1,V2,...]...: the game analysis a user runs
// before simulating. Checks every section of the scenario (so that a scenario check accepts
// runs with every command), then prints a readable report, or with --json one JSON object
// (docs/outputs.md lists the keys). With sweeps, the analysis of every point, one line each
// (or a JSON object with one entry per point); a point that a command would refuse (an
// inadmissible rho, say) is reported as such, not as an error, so that admissibility or
// contractivity can be mapped over a parameter. Writes no files.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/io/check_report.hpp"
#include "popsim/io/sweep_summary.hpp"
#include "popsim/io/trajectory_csv.hpp"
#include "popsim/scenario/plan.hpp"
#include "popsim/scenario/sweep.hpp"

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

using Json = nlohmann::ordered_json;

struct PointCheck {
  SweepPoint point;
  Scenario scenario;
  Violations refused;  // what a command that runs everything would refuse, in order
  ProblemAnalysis analysis;
};

// Every point read and checked; the analysis needs a well-formed problem, so a point whose game,
// protocol or delays are malformed is an error naming the point.
std::vector<PointCheck> check_points(const std::string& path,
                                     const std::vector<std::string>& sweeps,
                                     const GlobalOptions& global) {
  const ScenarioDocument document = document_for_command(path, global);
  std::vector<SweepAxis> axes;
  for (const std::string& sweep : sweeps) axes.push_back(parse_sweep(sweep));
  std::vector<std::string> notes;
  std::vector<PointCheck> checks;
  for (const SweepPoint& point : expand_sweep(axes)) {
    PointCheck check{point, {}, {}, {}};
    try {
      check.scenario = point_document(document, point, notes).read();
      Violations structure;
      check_problem_structure(check.scenario, structure);
      if (!structure.empty())
        throw InputError(check.scenario.origin.locate(structure.front().key),
                         structure.front().message);
    } catch (const InputError& e) {
      throw sweep_point_error(point, e);
    }
    check.refused = check_scenario(check.scenario, Uses::kEverything, limits_for(global));
    check.analysis = analyze(check.scenario);
    checks.push_back(std::move(check));
  }
  print_notes(notes, global);
  return checks;
}

std::string point_line(const PointCheck& c) {
  const GameAnalysis& a = c.analysis.game;
  const Protocol& protocol = c.scenario.populations.front().protocol;
  std::string line = fmt::format(
      "  {}: contractive {} ({}), rho_max {}, {} = {} {}, {} equilibri{}", c.point.folder,
      a.contractivity.contractive ? "yes" : "no", format_number(a.contractivity.eigenvalue),
      number_text(a.rho_max), scale_name(protocol), format_number(protocol.scale()),
      a.rho_admissible ? "admissible" : "NOT admissible", a.nash_equilibria.size(),
      a.nash_equilibria.size() == 1 ? "um" : "a");
  if (!c.refused.empty())
    line += fmt::format("; refused: {}: {}", c.refused.front().key, c.refused.front().message);
  return line + "\n";
}

int run_check_sweep(const std::string& path, const std::vector<std::string>& sweeps, bool as_json,
                    const GlobalOptions& global) {
  const std::vector<PointCheck> checks = check_points(path, sweeps, global);
  if (as_json) {
    Json points = Json::array();
    for (const PointCheck& c : checks) {
      Json entry;
      entry["sweep"] = sweep_point_json(c.point);
      entry["accepted"] = c.refused.empty();
      entry["refused"] = c.refused.empty() ? Json(nullptr)
                                           : Json{{"key", c.refused.front().key},
                                                  {"message", c.refused.front().message}};
      entry["check"] = check_json(c.scenario, c.analysis);
      points.push_back(std::move(entry));
    }
    fmt::print("{}\n", Json{{"scenario", path}, {"points", points}}.dump(2));
  } else if (!global.quiet) {
    fmt::print("popsim check: {} ({}), {} sweep points\n", checks.front().scenario.name, path,
               checks.size());
    for (const PointCheck& c : checks) fmt::print("{}", point_line(c));
  }
  return kSuccess;
}

CommandRunner install_check(CLI::App& app, const GlobalOptions& global) {
  auto* sub =
      app.add_subcommand("check",
                         "game analysis: contractive?, Nash equilibria, B, largest admissible rho, "
                         "Algorithm 1 constants");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  auto sweeps = std::make_shared<std::vector<std::string>>();
  sub->add_option("SCENARIO", *path, "scenario file (TOML)")->required();
  sub->add_flag("--json", *as_json, "print one JSON object (also with --quiet)");
  sub->add_option("--sweep", *sweeps,
                  "analyse every point, KEY=V1,V2,... (repeatable: cartesian product); points "
                  "a command would refuse are reported, not errors")
      ->type_name("KEY=V1,V2,...")
      ->allow_extra_args(false);
  return [path, as_json, sweeps, &global] {
    if (!sweeps->empty()) return run_check_sweep(*path, *sweeps, *as_json, global);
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
