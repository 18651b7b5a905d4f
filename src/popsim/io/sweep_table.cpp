
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "popsim/io/sweep_table.hpp"

#include "popsim/io/trajectory_csv.hpp"

namespace popsim {
namespace {

std::vector<std::string> quantity_union(const std::vector<EnsembleStatistics>& statistics) {
  std::vector<std::string> names;
  for (const EnsembleStatistics& s : statistics)
    for (const std::string& name : s.quantities)
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

// Mean and sd of `name` at the last row, NaN when the point lacks it.
Summary final_summary(const EnsembleStatistics& s, const std::string& name) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto found = std::find(s.quantities.begin(), s.quantities.end(), name);
  if (found == s.quantities.end() || s.times.empty()) return {kNaN, kNaN, kNaN, kNaN, kNaN};
  return s.at(static_cast<Index>(s.times.size()) - 1, found - s.quantities.begin());
}

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleStatistics>& statistics) {
  const std::vector<std::string> names = quantity_union(statistics);
  fmt::memory_buffer out;
  auto put = [&out](const auto&... parts) {
    (fmt::format_to(std::back_inserter(out), "{}", parts), ...);
  };
  for (const SweepAxis& axis : axes) put(csv_field(axis.key), ",");
  put("folder,replicates");
  for (const std::string& name : names) put(",", name, "_final_mean,", name, "_final_sd");
  put("\n");
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (const Override& o : points[k].overrides) put(csv_field(o.value), ",");
    put(csv_field(points[k].folder), ",", statistics[k].replicates);
    for (const std::string& name : names) {
      const Summary s = final_summary(statistics[k], name);
      put(",", format_number(s.mean), ",", format_number(s.sd));
    }
    put("\n");
  }
  return fmt::to_string(out);
}

}  // namespace popsim
