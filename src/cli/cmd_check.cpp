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

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/io/trajectory_csv.hpp"

namespace popsim::cli {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: an unbounded value is null (and explained in "notes").
Json finite_or_null(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

std::string scale_name(const Protocol& protocol) {
  return protocol.scale_key();
}

// The rate spec overrides the paper's constants of Algorithm 1.
bool overrides_constants(const RateSpec& rate) {
  if (const auto* paper = std::get_if<Algorithm1Spec>(&rate)) return paper->M || paper->B;
  if (const auto* measured = std::get_if<MeasuredAlgorithm1Spec>(&rate))
    return measured->B.has_value();
  return false;
}

// Why a number is what it is, wherever it is not simply exact.
std::vector<std::string> analysis_notes(const Scenario& scenario, const GameAnalysis& a) {
  std::vector<std::string> notes;
  const Protocol& protocol = scenario.populations.front().protocol;
  if (!a.contractivity.exact)
    notes.push_back(fmt::format(
        "contractivity_eigenvalue is the maximum over a deterministic sample of {} states of "
        "X_ext (DF is not constant)",
        a.contractivity.sample_size));
  if (!a.contractivity.contractive)
    notes.emplace_back(
        "the game is not contractive: Algorithm 1's convergence guarantee does "
        "not apply");
  if (!a.nash_exhaustive)
    notes.push_back(
        fmt::format("Nash equilibria found by {}; the list may be incomplete", a.nash_method));
  if (a.nash_equilibria.empty())
    notes.emplace_back("no Nash equilibrium passed the check (Nash inequality to 1e-9)");
  if (protocol.always_admissible())
    notes.emplace_back(
        "logit probabilities are a distribution for every eta: rho_max is null "
        "(unbounded) and every eta is admissible");
  else if (!std::isfinite(a.rho_max))
    notes.emplace_back(
        "rho_max is null: no revision scale makes a switch probability exceed 1 "
        "(the payoffs never differ)");
  else if (!a.rho_max_exact)
    notes.emplace_back(
        "rho_max is estimated from a deterministic sample of X_ext refined by a "
        "local search; it is not exact");
  if (!a.rho_admissible)
    notes.push_back(fmt::format(
        "{} = {} exceeds rho_max = {}: some switch probabilities would "
        "exceed 1",
        scale_name(protocol), format_number(protocol.scale()), format_number(a.rho_max)));
  if (!a.algorithm1_applies)
    notes.emplace_back("Algorithm 1 needs the smith protocol: algorithm1.M is null");
  if (overrides_constants(scenario.populations.front().rate))
    notes.emplace_back(
        "the scenario overrides rate.M or rate.B; algorithm1 here shows the "
        "paper's formula");
  return notes;
}

// Each population's own bounds (a problem with several populations).
Json populations_json(const ProblemAnalysis& analysis) {
  Json list = Json::array();
  for (const PopulationAnalysis& p : analysis.populations)
    list.push_back({{"name", p.name},
                    {"n", p.n},
                    {"mass", p.mass},
                    {"B", p.B},
                    {"rho_max", finite_or_null(p.rho_max)},
                    {"rho_max_exact", p.rho_max_exact},
                    {"rho_admissible", p.rho_admissible},
                    {"algorithm1",
                     {{"M", p.algorithm1_applies ? Json(p.M) : Json(nullptr)},
                      {"d_max", p.d_max},
                      {"B", p.B}}}});
  return list;
}

Json check_json(const Scenario& scenario, const ProblemAnalysis& analysis) {
  const GameAnalysis& a = analysis.game;
  const Protocol& protocol = scenario.populations.front().protocol;
  Json json;
  json["scenario"] = scenario.source;
  json["name"] = scenario.name;
  json["n"] = a.n;
  json["game"] = {{"kind", scenario.game.kind()}};
  // The scale under its scenario key (rho or eta) and under a generic name for scripts.
  json["protocol"] = {{"kind", protocol.kind()},
                      {scale_name(protocol), protocol.scale()},
                      {"scale", protocol.scale()}};
  json["contractive"] = a.contractivity.contractive;
  json["contractivity_eigenvalue"] = a.contractivity.eigenvalue;
  json["contractivity_exact"] = a.contractivity.exact;
  json["B"] = a.B;
  Json equilibria = Json::array();
  for (const Vector& x : a.nash_equilibria)
    equilibria.push_back(std::vector<double>(x.begin(), x.end()));
  json["nash_equilibria"] = std::move(equilibria);
  json["nash_method"] = a.nash_method;
  json["nash_exhaustive"] = a.nash_exhaustive;
  json["rho_max"] = finite_or_null(a.rho_max);
  json["rho_max_exact"] = a.rho_max_exact;
  json["rho_admissible"] = a.rho_admissible;
  json["algorithm1"] = {
      {"M", a.algorithm1_applies ? Json(a.M) : Json(nullptr)}, {"d_max", a.d_max}, {"B", a.B}};
  if (scenario.population_count() > 1) {
    json["coupling"] = scenario.coupling == Coupling::kShared ? "shared" : "blocks";
    json["populations"] = populations_json(analysis);
  }
  json["notes"] = analysis_notes(scenario, a);
  return json;
}

std::string state_text(const Vector& x) {
  std::string text = "(";
  for (Index i = 0; i < x.size(); ++i) text += (i ? ", " : "") + format_number(x[i]);
  return text + ")";
}

std::string number_text(double value) {
  return std::isfinite(value) ? format_number(value) : "unbounded";
}

std::string check_report(const Scenario& scenario, const ProblemAnalysis& analysis) {
  const GameAnalysis& a = analysis.game;
  const Protocol& protocol = scenario.populations.front().protocol;
  std::string out = fmt::format("popsim check: {} ({})\n", scenario.name, scenario.source);
  out += fmt::format("  game         {}, n = {}\n", scenario.game.kind(), a.n);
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
    for (const PopulationAnalysis& p : analysis.populations)
      out += fmt::format(
          "  population   {}: n = {}, mass {}, B = {}, rho_max = {} ({}), "
          "Algorithm 1 M = {}, d_max = {}\n",
          p.name, p.n, format_number(p.mass), format_number(p.B), number_text(p.rho_max),
          p.rho_admissible ? "admissible" : "NOT admissible",
          p.algorithm1_applies ? format_number(p.M) : "n/a", format_number(p.d_max));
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
