#include "popsim/io/sweep_summary.hpp"

#include "popsim/io/summary.hpp"

namespace popsim {
namespace {

nlohmann::ordered_json options_json(const SweepMetricOptions& options) {
  return {{"tail", options.tail},
          {"near", {{"distance", options.near.distance}, {"transit", options.near.transit}}}};
}

}  // namespace

nlohmann::ordered_json sweep_point_json(const SweepPoint& point) {
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const Override& o : point.overrides) values[o.key] = o.value;
  return values;
}

nlohmann::ordered_json ensemble_metrics_json(const PointMetrics& metrics,
                                             const SweepMetricOptions& options) {
  nlohmann::ordered_json json = options_json(options);
  json["paths"] = metrics.paths;
  json["reached"] = metrics.reached;
  for (const SweepMetric& metric : kSweepMetrics) {
    const MetricSummary& s = metrics.*metric.summary;
    json[metric.name] = {
        {"mean", json_number(s.mean)}, {"sd", json_number(s.sd)}, {"ci95", json_number(s.ci95)}};
  }
  return json;
}

nlohmann::ordered_json path_metrics_json(const OnePathMetrics& metrics,
                                         const SweepMetricOptions& options) {
  nlohmann::ordered_json json = options_json(options);
  json["reached"] = metrics.reached;
  for (const SweepMetric& metric : kSweepMetrics)
    json[metric.name] = json_number(metrics.*metric.value);
  return json;
}

}  // namespace popsim
