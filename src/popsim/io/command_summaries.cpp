#include "popsim/io/command_summaries.hpp"

#include "popsim/io/summary.hpp"

namespace popsim {
namespace {

// lambda_updates (the first population's), and with several populations rate_updates: every
// population's, by name.
void add_rate_updates(const Problem& problem,
                      const std::vector<std::vector<RateUpdate>>& rate_updates,
                      const std::vector<RateUpdate>& first, nlohmann::ordered_json& json) {
  json["lambda_updates"] = rate_updates_json(first);
  if (problem.population_count() == 1) return;
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (std::size_t p = 0; p < rate_updates.size(); ++p)
    all[problem.populations[p].name] = rate_updates_json(rate_updates[p]);
  json["rate_updates"] = all;
}

double per_second(std::uint64_t count, double wall_s) {
  return wall_s > 0.0 ? static_cast<double>(count) / wall_s : 0.0;
}

}  // namespace

nlohmann::ordered_json meanfield_summary_json(const Scenario& scenario,
                                              const MeanfieldResult& result,
                                              const QuantityContext& context, double wall_s) {
  nlohmann::ordered_json json = summary_header("meanfield", scenario, wall_s);
  json["steps"] = result.steps;
  add_rate_updates(scenario, result.rate_updates, result.lambda_updates, json);
  json["final"] = final_row_json(result.path, context);
  const MeanfieldOptions options = meanfield_options(scenario, scenario.meanfield);
  json["method"] = {{"scheme", "rk4 method of steps, conservative flux history"},
                    {"step", options.step},
                    {"output_step", options.output_step},
                    {"horizon", options.horizon},
                    {"steps_redone_at_kinks", result.stats.rejected},
                    {"kinks", result.stats.kinks}};
  return json;
}

nlohmann::ordered_json simulate_summary_json(const Scenario& scenario,
                                             const SimulationResult& result,
                                             const QuantityContext& context, double wall_s) {
  nlohmann::ordered_json summary = summary_header("simulate", scenario, wall_s);
  summary["seed"] = scenario.agents.seed;
  summary["N"] = scenario.agents.N;
  summary["method"] = method_name(scenario.agents.method);
  summary["events"] = result.events;
  summary["events_per_s"] = per_second(result.events, result.wall_s);
  if (scenario.agents.method == AgentMethod::kTauLeap) {
    // A leap moves many agents at once: agents per second says nothing about the simulator's
    // speed, leaps per second does.
    summary["agents_moved"] = result.events;
    summary["leaps"] = result.leaps;
    summary["leaps_per_s"] = per_second(result.leaps, result.wall_s);
  }
  add_rate_updates(scenario, result.rate_updates, result.lambda_updates, summary);
  summary["final"] = final_row_json(result.path, context);
  return summary;
}

nlohmann::ordered_json ensemble_summary_json(const Scenario& scenario, int replicates,
                                             ThreadCount threads, std::size_t store_bytes,
                                             double wall_s) {
  nlohmann::ordered_json summary = summary_header("ensemble", scenario, wall_s);
  summary["replicates"] = replicates;
  put_threads(summary, threads);
  summary["seed"] = scenario.agents.seed;
  summary["N"] = scenario.agents.N;
  summary["store_bytes"] = store_bytes;
  return summary;
}

nlohmann::ordered_json validation_summary_json(const Scenario& scenario,
                                               const std::vector<ValidationRow>& rows,
                                               const ValidationVerdict& verdict,
                                               ThreadCount threads, double wall_s) {
  nlohmann::ordered_json summary = summary_header("validate", scenario, wall_s);
  nlohmann::ordered_json sizes = nlohmann::ordered_json::array(), means = sizes, cis = sizes,
                         mean_paths = sizes;
  for (const ValidationRow& row : rows) {
    sizes.push_back(row.N);
    means.push_back(row.sup_error_mean);
    cis.push_back(row.sup_error_ci95);
    mean_paths.push_back(row.mean_path_error);
  }
  summary["N"] = sizes;
  summary["sup_error_mean"] = means;
  summary["sup_error_ci95"] = cis;
  summary["mean_path_error"] = mean_paths;
  summary["slope"] = verdict.slope;
  summary["slope_ci"] = {verdict.slope_ci_low, verdict.slope_ci_high};
  summary["slope_range"] = {SlopeRange{}.low, SlopeRange{}.high};
  summary["errors_decrease"] = verdict.errors_decrease;
  summary["errors_decrease_beyond_noise"] = verdict.decrease_beyond_noise;
  summary["verdict"] = outcome_name(verdict.outcome);
  summary["reason"] = verdict.reason;
  summary["pass"] = verdict.pass;
  summary["replicates"] = rows.front().replicates;
  put_threads(summary, threads);
  summary["seed"] = scenario.agents.seed;
  summary["method"] = method_name(scenario.agents.method);
  return summary;
}

}  // namespace popsim
