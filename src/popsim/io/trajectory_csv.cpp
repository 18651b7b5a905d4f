#include "popsim/io/trajectory_csv.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cmath>

namespace popsim {

std::string format_number(double value) {
  if (std::isnan(value)) return "";
  return fmt::format("{}", value);
}

namespace {

// format_number(value) appended to `out` in place, without a string (an allocation) per number,
// the format compiled (no parse of "{}" per number) and written through fmt's own appender
// (not a character at a time): the same bytes, in less of a small run's time.
void append_number(fmt::memory_buffer& out, double value) {
  if (!std::isnan(value)) fmt::format_to(fmt::appender(out), FMT_COMPILE("{}"), value);
}

}  // namespace

std::string trajectory_csv(const Trajectory& path, const QuantityContext& context) {
  const auto names = trajectory_quantities(context, path.strategies());
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,{}\n", fmt::join(names, ","));
  std::vector<double> row(names.size());
  for (Index r = 0; r < path.rows(); ++r) {
    trajectory_quantities_row(path, r, context, row.data());
    append_number(out, path.time(r));
    for (double v : row) {
      out.push_back(',');
      append_number(out, v);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace popsim
