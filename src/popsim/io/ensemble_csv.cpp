#include "popsim/io/ensemble_csv.hpp"

#include <fmt/format.h>

#include "popsim/io/sweep_table.hpp"
#include "popsim/io/trajectory_csv.hpp"

namespace popsim {

std::string ensemble_csv(const EnsembleStatistics& statistics, const std::vector<Override>& point) {
  fmt::memory_buffer out;
  std::string keys, values;  // the point's leading columns, empty without a sweep
  for (const Override& o : point) {
    keys += csv_field(o.key) + ",";
    values += csv_field(o.value) + ",";
  }
  fmt::format_to(std::back_inserter(out), "{}t,quantity,mean,sd,q05,q50,q95\n", keys);
  for (std::size_t row = 0; row < statistics.times.size(); ++row) {
    const std::string t = format_number(statistics.times[row]);
    for (std::size_t k = 0; k < statistics.quantities.size(); ++k) {
      const Summary& s = statistics.cells[row * statistics.quantities.size() + k];
      fmt::format_to(std::back_inserter(out), "{}{},{},{},{},{},{},{}\n", values, t,
                     statistics.quantities[k], format_number(s.mean), format_number(s.sd),
                     format_number(s.q05), format_number(s.q50), format_number(s.q95));
    }
  }
  return fmt::to_string(out);
}

}  // namespace popsim
