#include "popsim/validate/population_errors.hpp"

#include <algorithm>
#include <cmath>

#include "popsim/ensemble/statistics.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim {

std::vector<PopulationError> population_errors(const ReplicateStore& store,
                                               const Trajectory& reference, const Layout& layout) {
  check_same_grid(store, reference);
  std::vector<PopulationError> out;
  const int replicates = store.replicates();
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    std::vector<double> sups;
    for (int r = 0; r < replicates; ++r) {
      double sup = 0.0;
      for (Index row = 0; row < store.rows(); ++row) {
        const Eigen::Map<const Vector> x(store.x(r, row) + b.offset, b.size);
        sup = std::max(sup, (x - reference.x(row).segment(b.offset, b.size)).norm());
      }
      sups.push_back(sup);
    }
    const Summary s = summarize(sups);
    out.push_back({s.mean, replicates > 1 ? student_t_975(replicates - 1) * s.sd /
                                                std::sqrt(static_cast<double>(replicates))
                                          : 0.0});
  }
  return out;
}

std::vector<std::vector<PopulationError>> population_errors(
    const std::vector<ReplicateStore>& stores, const Trajectory& reference, const Layout& layout) {
  std::vector<std::vector<PopulationError>> out;
  for (const ReplicateStore& store : stores)
    out.push_back(population_errors(store, reference, layout));
  return out;
}

double population_slope(const std::vector<Count>& sizes,
                        const std::vector<std::vector<PopulationError>>& errors, int population) {
  std::vector<double> log_n, log_error;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    log_n.push_back(std::log(static_cast<double>(sizes[k])));
    log_error.push_back(std::log(errors[k][static_cast<std::size_t>(population)].sup_error_mean));
  }
  return least_squares_slope(log_n, log_error);
}

}  // namespace popsim
