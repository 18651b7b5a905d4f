#include "popsim/io/check_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "popsim/io/trajectory_csv.hpp"

namespace popsim {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: an unbounded value is null (and explained in "notes").
Json finite_or_null(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

// The rate spec overrides the paper's constants of Algorithm 1.
bool overrides_constants(const RateSpec& rate) {
  if (const auto* paper = std::get_if<Algorithm1Spec>(&rate)) return paper->M || paper->B;
  if (const auto* measured = std::get_if<MeasuredAlgorithm1Spec>(&rate))
    return measured->B.has_value();
  return false;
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

}  // namespace

namespace {

// A warning per population whose transit times are unbounded: what stands in for d_max.
std::vector<std::string> transit_notes(const Scenario& scenario) {
  std::vector<std::string> notes;
  for (int p = 0; p < scenario.population_count(); ++p) {
    const Delays& delays = scenario.populations[static_cast<std::size_t>(p)].delays;
    std::string unbounded;
    for (Index j = 0; j < delays.size(); ++j)
      for (Index i = 0; i < delays.size(); ++i) {
        const TransitLaw& law = delays.law_of(j, i);
        if (i != j && delays.allowed(j, i) && delays.d(j, i) > 0.0 && !law.bounded() &&
            unbounded.find(law.describe()) == std::string::npos)
          unbounded += (unbounded.empty() ? "" : ", ") + law.describe();
      }
    if (unbounded.empty()) continue;
    notes.push_back(fmt::format(
        "{}delays: the transit times ({}) are unbounded; d_max, Algorithm 1's M and the rate "
        "policies' periods use each law's {} quantile (d_max = {})",
        population_prefix(scenario, p), unbounded, Delays::kReachQuantile,
        format_number(delays.max())));
  }
  return notes;
}

}  // namespace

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
        protocol.scale_key(), format_number(protocol.scale()), format_number(a.rho_max)));
  if (!a.algorithm1_applies)
    notes.emplace_back("Algorithm 1 needs the smith protocol: algorithm1.M is null");
  if (overrides_constants(scenario.populations.front().rate))
    notes.emplace_back(
        "the scenario overrides rate.M or rate.B; algorithm1 here shows the "
        "paper's formula");
  for (std::string& note : transit_notes(scenario)) notes.push_back(std::move(note));
  return notes;
}

nlohmann::ordered_json check_json(const Scenario& scenario, const ProblemAnalysis& analysis) {
  const GameAnalysis& a = analysis.game;
  const Protocol& protocol = scenario.populations.front().protocol;
  Json json;
  json["scenario"] = scenario.source;
  json["name"] = scenario.name;
  json["n"] = a.n;
  json["game"] = {{"kind", scenario.game.kind()}};
  // The scale under its scenario key (rho or eta) and under a generic name for scripts.
  json["protocol"] = {{"kind", protocol.kind()},
                      {protocol.scale_key(), protocol.scale()},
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

}  // namespace popsim
