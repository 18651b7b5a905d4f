#include "popsim/io/sweep_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <limits>

#include "popsim/io/trajectory_csv.hpp"

namespace popsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The points' quantity names, each once, in the order they first appear.
void add_names(std::vector<std::string>& names, const std::vector<std::string>& more) {
  for (const std::string& name : more)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

// Position of `name` in `names`, or -1.
std::ptrdiff_t position(const std::vector<std::string>& names, const std::string& name) {
  const auto found = std::find(names.begin(), names.end(), name);
  return found == names.end() ? -1 : found - names.begin();
}

// Mean and sd of `name` at the last row, NaN when the point lacks it.
Summary final_summary(const EnsembleStatistics& s, const std::string& name) {
  const std::ptrdiff_t k = position(s.quantities, name);
  if (k < 0 || s.times.empty()) return {kNaN, kNaN, kNaN, kNaN, kNaN};
  return s.at(static_cast<Index>(s.times.size()) - 1, k);
}

// A table built line by line: put(...) appends its parts.
class Table {
 public:
  template <class... Parts>
  void put(const Parts&... parts) {
    (fmt::format_to(std::back_inserter(out_), "{}", parts), ...);
  }
  // The swept keys and `folder`; on a point's line its values and folder.
  void point_header(const std::vector<SweepAxis>& axes) {
    for (const SweepAxis& axis : axes) put(csv_field(axis.key), ",");
    put("folder");
  }
  void point_values(const SweepPoint& point) {
    for (const Override& o : point.overrides) put(csv_field(o.value), ",");
    put(csv_field(point.folder));
  }
  std::string text() const { return fmt::to_string(out_); }

 private:
  fmt::memory_buffer out_;
};

}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleStatistics>& statistics,
                      const std::vector<PointMetrics>& metrics) {
  std::vector<std::string> names;
  for (const EnsembleStatistics& s : statistics) add_names(names, s.quantities);
  Table table;
  table.point_header(axes);
  table.put(",replicates");
  for (const std::string& name : names) table.put(",", name, "_final_mean,", name, "_final_sd");
  table.put(",reached");
  for (const SweepMetric& m : kSweepMetrics)
    table.put(",", m.name, "_mean,", m.name, "_sd,", m.name, "_ci95");
  table.put("\n");
  for (std::size_t k = 0; k < points.size(); ++k) {
    table.point_values(points[k]);
    table.put(",", statistics[k].replicates);
    for (const std::string& name : names) {
      const Summary s = final_summary(statistics[k], name);
      table.put(",", format_number(s.mean), ",", format_number(s.sd));
    }
    table.put(",", metrics[k].reached);
    for (const SweepMetric& m : kSweepMetrics) {
      const MetricSummary& s = metrics[k].*m.summary;
      table.put(",", format_number(s.mean), ",", format_number(s.sd), ",", format_number(s.ci95));
    }
    table.put("\n");
  }
  return table.text();
}

FinalQuantities final_quantities(const Trajectory& path, const QuantityContext& context) {
  FinalQuantities final{trajectory_quantities(context, path.strategies()), {}};
  final.values.resize(final.names.size(), kNaN);
  if (path.rows() > 0)
    trajectory_quantities_row(path, path.rows() - 1, context, final.values.data());
  return final;
}

std::string meanfield_sweep_csv(const std::vector<SweepAxis>& axes,
                                const std::vector<SweepPoint>& points,
                                const std::vector<FinalQuantities>& finals,
                                const std::vector<OnePathMetrics>& metrics) {
  std::vector<std::string> names;
  for (const FinalQuantities& f : finals) add_names(names, f.names);
  Table table;
  table.point_header(axes);
  for (const std::string& name : names) table.put(",", name, "_final");
  table.put(",reached");
  for (const SweepMetric& m : kSweepMetrics) table.put(",", m.name);
  table.put("\n");
  for (std::size_t k = 0; k < points.size(); ++k) {
    table.point_values(points[k]);
    for (const std::string& name : names) {
      const std::ptrdiff_t at = position(finals[k].names, name);
      table.put(",", format_number(at < 0 ? kNaN : finals[k].values[at]));
    }
    table.put(",", metrics[k].reached ? "true" : "false");
    for (const SweepMetric& m : kSweepMetrics) table.put(",", format_number(metrics[k].*m.value));
    table.put("\n");
  }
  return table.text();
}

}  // namespace popsim
