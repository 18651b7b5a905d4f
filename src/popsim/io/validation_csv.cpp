#include "popsim/io/validation_csv.hpp"

#include <fmt/format.h>

#include "popsim/io/trajectory_csv.hpp"

namespace popsim {

std::string validation_csv(const std::vector<ValidationRow>& rows) {
  std::string out = "N,replicates,sup_error_mean,sup_error_ci95,mean_path_error\n";
  for (const ValidationRow& row : rows)
    out += fmt::format("{},{},{},{},{}\n", row.N, row.replicates, format_number(row.sup_error_mean),
                       format_number(row.sup_error_ci95), format_number(row.mean_path_error));
  return out;
}

}  // namespace popsim
