// tune_bench.csv, tune_bench.md and curves.csv from the results of run_bench.
#include <fmt/format.h>

#include <cmath>

#include "popsim/io/bench_report.hpp"
#include "popsim/io/trajectory_csv.hpp"

namespace popsim {
namespace {

struct Mode {
  const char* name;
  const PathMetrics& metrics;
  const BenchPath& path;
};

std::vector<Mode> modes_of(const BenchOutcome& out) {
  std::vector<Mode> modes{{"meanfield", out.meanfield, out.meanfield_path}};
  if (out.has_agents) modes.push_back({"agents", out.agents, out.agents_path});
  return modes;
}

// "12.3" when reached, "> 1e+05" (the horizon, a lower bound) when not.
std::string time_cell(const PathMetrics& m) {
  return m.reached ? fmt::format("{:.4g}", m.t_reach) : fmt::format("> {:.4g}", m.t_reach);
}

// How many times sooner than the baseline (the bench's first policy) a case gets there:
// t_baseline / t, a lower bound ">= " when only the baseline missed it; "-" when this case
// missed it (no claim).
std::string speedup_cell(const PathMetrics& m, const PathMetrics& baseline) {
  if (!m.reached) return "-";
  if (m.t_reach == 0.0) return baseline.reached && baseline.t_reach == 0.0 ? "1" : "inf";
  return fmt::format("{}{:.3g}", baseline.reached ? "" : ">= ", baseline.t_reach / m.t_reach);
}

// Some policy decides by computation of its own (the predictive policy): the table then shows
// what its decisions cost (a bench without one keeps its columns).
bool reports_decisions(const BenchResults& results) {
  for (const BenchOutcome& o : results.outcomes)
    if (o.meanfield_work.decisions > 0) return true;
  return false;
}

std::string decision_cells(const BenchOutcome& o) {
  const RuleWork& w = o.meanfield_work;
  if (w.decisions == 0) return " - | - |";
  return fmt::format(" {} | {:.3g} |", w.decisions,
                     1e3 * w.seconds / static_cast<double>(w.decisions));
}

std::size_t baseline_index(const BenchSpec& spec, std::size_t k) {
  return k - k % spec.policies.size();  // game-major: the game's first policy
}

}  // namespace

std::string bench_csv(const BenchSpec& spec, const BenchResults& results) {
  std::string out =
      "game,policy,mode,reached,t_reach,transit_integral,final_lambda,final_distance,"
      "final_transit,replicates_reached,replicates\n";
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    const BenchOutcome& o = results.outcomes[k];
    for (const Mode& mode : modes_of(o)) {
      const PathMetrics& m = mode.metrics;
      const bool agents = std::string(mode.name) == "agents";
      out += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{}\n", spec.cases[k].game, spec.cases[k].policy, mode.name,
          m.reached ? "true" : "false", format_number(m.t_reach), format_number(m.transit_integral),
          format_number(m.final_lambda), format_number(m.final_distance),
          format_number(m.final_transit), agents ? std::to_string(o.replicates_reached) : "",
          agents ? std::to_string(spec.agents.replicates) : "");
    }
  }
  return out;
}

std::string bench_markdown(const BenchSpec& spec, const BenchResults& results) {
  const bool agents = spec.agents.enabled;
  std::string out = fmt::format(
      "Neighbourhood: distance to the nearest Nash equilibrium <= {} and transit share <= {}, "
      "from the time given to the horizon. \"> T\": not reached by the horizon T (a lower "
      "bound). Speed-up: against the first policy, {}.",
      spec.thresholds.distance, spec.thresholds.transit, spec.policies.front());
  if (agents)
    out += fmt::format(" Agents: the ensemble-mean path of {} replicates of N = {}.",
                       spec.agents.replicates, spec.agents.N);
  out += "\n\n| game | policy | MF time | MF speed-up | MF transit integral | MF final lambda |";
  out += agents ? " agents time | agents speed-up | agents transit integral | agents final "
                  "lambda | replicates reached |"
                : "";
  const bool decisions = reports_decisions(results);
  out += decisions ? " MF decisions | MF ms per decision |\n" : "\n";
  out += agents ? "|---|---|---|---|---|---|---|---|---|---|---|" : "|---|---|---|---|---|---|";
  out += decisions ? "---|---|\n" : "\n";
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    const BenchOutcome& o = results.outcomes[k];
    const BenchOutcome& base = results.outcomes[baseline_index(spec, k)];
    out += fmt::format("| {} | {} | {} | {} | {:.3g} | {:.3g} |", spec.cases[k].game,
                       spec.cases[k].policy, time_cell(o.meanfield),
                       speedup_cell(o.meanfield, base.meanfield), o.meanfield.transit_integral,
                       o.meanfield.final_lambda);
    if (agents)
      out += fmt::format(" {} | {} | {:.3g} | {:.3g} | {}/{} |", time_cell(o.agents),
                         speedup_cell(o.agents, base.agents), o.agents.transit_integral,
                         o.agents.final_lambda, o.replicates_reached, spec.agents.replicates);
    if (decisions) out += decision_cells(o);
    out += "\n";
  }
  return out;
}

std::string bench_curves_csv(const BenchSpec& spec, const BenchResults& results) {
  std::string out = "game,policy,mode,t,distance,transit,lambda\n";
  for (std::size_t k = 0; k < spec.cases.size(); ++k)
    for (const Mode& mode : modes_of(results.outcomes[k])) {
      const BenchPath& p = mode.path;
      double next = 0.0;  // rows at t = 0 and then about 100 per decade of time
      for (std::size_t r = 0; r < p.t.size(); ++r) {
        if (p.t[r] < next && r + 1 != p.t.size()) continue;
        next = std::max(p.t[r] * 1.0233, p.t[r] + 1e-12);
        out += fmt::format("{},{},{},{},{},{},{}\n", spec.cases[k].game, spec.cases[k].policy,
                           mode.name, format_number(p.t[r]), format_number(p.distance[r]),
                           format_number(p.transit[r]), format_number(p.lambda[r]));
      }
    }
  return out;
}

}  // namespace popsim
