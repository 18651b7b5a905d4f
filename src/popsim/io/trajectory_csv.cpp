#include "popsim/io/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cmath>

namespace popsim {

std::string format_number(double value) {
  if (std::isnan(value)) return "";
  return fmt::format("{}", value);
}

std::string trajectory_csv(const Trajectory& path, const QuantityContext& context) {
  const auto names = trajectory_quantities(context, path.strategies());
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,{}\n", fmt::join(names, ","));
  std::vector<double> row(names.size());
  for (Index r = 0; r < path.rows(); ++r) {
    trajectory_quantities_row(path, r, context, row.data());
    fmt::format_to(std::back_inserter(out), "{}", format_number(path.time(r)));
    for (double v : row) fmt::format_to(std::back_inserter(out), ",{}", format_number(v));
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace popsim
