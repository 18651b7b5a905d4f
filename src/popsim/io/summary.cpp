#include "popsim/io/summary.hpp"

#include <cmath>

#include "popsim/core/atomic_file.hpp"
#include "popsim/core/version.hpp"

namespace popsim {

nlohmann::ordered_json summary_header(const std::string& command, const Scenario& scenario,
                                      double wall_s) {
  nlohmann::ordered_json json;
  json["command"] = command;
  json["scenario"] = scenario.source;
  json["name"] = scenario.name;
  json["version"] = version();
  json["wall_s"] = wall_s;
  return json;
}

nlohmann::ordered_json rate_updates_json(const std::vector<RateUpdate>& updates) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const RateUpdate& u : updates) list.push_back({u.t, u.lambda});
  return list;
}

void put_threads(nlohmann::ordered_json& summary, ThreadCount threads) {
  summary["threads"] = threads.used;
  summary["threads_requested"] = threads.requested;
}

nlohmann::ordered_json json_number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json final_row_json(const Trajectory& path, const QuantityContext& context) {
  nlohmann::ordered_json row = nlohmann::ordered_json::object();
  if (path.rows() == 0) return row;
  const Index last = path.rows() - 1;
  const auto names = trajectory_quantities(context, path.strategies());
  std::vector<double> values(names.size());
  trajectory_quantities_row(path, last, context, values.data());
  row["t"] = path.time(last);
  for (std::size_t k = 0; k < names.size(); ++k) row[names[k]] = json_number(values[k]);
  return row;
}

void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& json) {
  write_file_atomically(path, json.dump(2) + "\n");
}

}  // namespace popsim
