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

std::string validation_populations_csv(const Problem& problem, const std::vector<Count>& sizes,
                                       const std::vector<std::vector<PopulationError>>& errors) {
  std::string out = "N,population,sup_error_mean,sup_error_ci95\n";
  for (std::size_t k = 0; k < sizes.size(); ++k)
    for (std::size_t q = 0; q < problem.populations.size(); ++q)
      out += fmt::format("{},{},{},{}\n", sizes[k], problem.populations[q].name,
                         format_number(errors[k][q].sup_error_mean),
                         format_number(errors[k][q].sup_error_ci95));
  return out;
}

nlohmann::ordered_json population_validation_json(
    const Problem& problem, const std::vector<Count>& sizes,
    const std::vector<std::vector<PopulationError>>& errors) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t q = 0; q < problem.populations.size(); ++q) {
    nlohmann::ordered_json means = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < sizes.size(); ++k) means.push_back(errors[k][q].sup_error_mean);
    list.push_back({{"name", problem.populations[q].name},
                    {"sup_error_mean", means},
                    {"slope", population_slope(sizes, errors, static_cast<int>(q))}});
  }
  return list;
}

}  // namespace popsim
