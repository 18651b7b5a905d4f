#include "popsim/io/bench_summary.hpp"
#include "popsim/core/version.hpp"

#include <string>

namespace popsim {
namespace {

nlohmann::ordered_json metrics_json(const PathMetrics& m) {
  return {{"reached", m.reached},
          {"t_reach", m.t_reach},
          {"t_reach_is_lower_bound", !m.reached},
          {"transit_integral", m.transit_integral},
          {"final_lambda", m.final_lambda},
          {"final_distance", m.final_distance},
          {"final_transit", m.final_transit}};
}

}  // namespace

nlohmann::ordered_json bench_summary_json(const BenchSpec& spec, const BenchResults& results,
                                          ThreadCount threads, double wall_s) {
  nlohmann::ordered_json json;
  json["command"] = "tune-bench";
  json["bench"] = spec.source;
  json["name"] = spec.name;
  json["version"] = version();
  json["wall_s"] = wall_s;
  json["threads"] = threads.used;
  json["thresholds"] = {{"distance", spec.thresholds.distance},
                        {"transit", spec.thresholds.transit}};
  json["agents"] = {{"enabled", spec.agents.enabled},
                    {"N", spec.agents.N},
                    {"replicates", spec.agents.replicates},
                    {"seed", spec.agents.seed},
                    {"method", spec.agents.method ? std::string(method_name(*spec.agents.method))
                                                  : "each game file's agents.method"},
                    {"events", results.events},
                    {"metrics_of", "the ensemble-mean path (x and transit averaged)"}};
  json["games"] = spec.games;
  json["policies"] = spec.policies;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    const BenchCase& c = spec.cases[k];
    const BenchOutcome& o = results.outcomes[k];
    nlohmann::ordered_json row = {{"game", c.game},
                                  {"policy", c.policy},
                                  {"horizon", c.problem.time.horizon},
                                  {"meanfield", metrics_json(o.meanfield)},
                                  {"meanfield_wall_s", o.mean_wall_s}};
    if (o.has_agents) {
      row["agents"] = metrics_json(o.agents);
      row["agents"]["replicates_reached"] = o.replicates_reached;
    }
    rows.push_back(row);
  }
  json["results"] = rows;
  json["threads_requested"] = threads.requested;
  return json;
}

}  // namespace popsim
