// What an ensemble keeps of its replicates: exactly what the statistics need and no more.
//
// Exact quantiles need every replicate's value at every (output time, quantity), so nothing can
// be reduced on the fly. The store keeps, per replicate and output row, the 2n primary values
// x_1..x_n, y_1..y_n as doubles (the derived columns y, storage and dist_ne are recomputed from
// them when the statistics are taken, and lambda, piecewise constant, is kept as its list of
// changes). Memory: rows * replicates * 2n * 8 bytes plus one time column; for 10^4 replicates
// of a 3-strategy game with 1001 output rows that is 480.5 MB (storing all 10 quantities would
// be 801 MB, too close to 1 GiB). See bytes_needed().
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/core/types.hpp"

namespace popsim {

class ReplicateStore {
 public:
  explicit ReplicateStore(int replicates = 0);

  // Bytes the primary values of `replicates` paths of `rows` rows and `strategies` strategies
  // take (the lambda change lists and the time column come on top, and are small).
  static std::size_t bytes_needed(int replicates, Index rows, Index strategies);

  // Stores replicate r's path. Safe to call concurrently for distinct r. The first path fixes
  // the output grid; a later path on another grid (rows, strategies or times) is a
  // RuntimeFailure, as is storing the same replicate twice.
  void put(int replicate, const Trajectory& path);

  int replicates() const { return replicates_; }
  bool complete() const;
  bool has(int replicate) const { return stored_[static_cast<std::size_t>(replicate)] != 0; }
  Index rows() const { return rows_; }
  Index strategies() const { return n_; }
  Time time(Index row) const { return times_[static_cast<std::size_t>(row)]; }
  const std::vector<Time>& times() const { return times_; }

  // x(r, row)[i] = x_{i+1}, y(r, row)[i] = y_{i+1} (share in transit to i+1).
  const double* x(int replicate, Index row) const { return slot(replicate, row); }
  const double* y(int replicate, Index row) const { return slot(replicate, row) + n_; }
  double lambda(int replicate, Index row, int population = 0) const;
  int populations() const { return populations_; }

  // Replicate r's row as a one-row-at-a-time view for trajectory_quantities_row().
  void append_row_to(int replicate, Index row, Trajectory& out, Vector& x_buf, Vector& y_buf) const;

  std::size_t bytes() const;
  // The primary values, [row][replicate][x_1..x_n, y_1..y_n], for views without copies.
  const double* values_data() const { return values_.data(); }

 private:
  void allocate_for(const Trajectory& path);
  std::vector<std::pair<Index, double>>& changes_of(int replicate, int population) {
    return lambda_changes_[static_cast<std::size_t>(replicate) * populations_ +
                           static_cast<std::size_t>(population)];
  }
  static constexpr int kMaxLambdaColumns = 16;  // on the stack in append_row_to
  void check_grid(const Trajectory& path) const;
  const double* slot(int replicate, Index row) const {
    return values_.data() + (static_cast<std::size_t>(row) * replicates_ + replicate) * 2 * n_;
  }

  int replicates_;
  Index rows_ = 0;
  Index n_ = 0;
  int populations_ = 1;
  std::unique_ptr<std::once_flag> allocated_;  // behind a pointer: the store stays movable
  std::vector<Time> times_;
  // Layout [row][replicate][x_1..x_n, y_1..y_n]: the statistics walk one row at a time.
  std::vector<double> values_;
  // Per replicate and population: (first row, lambda) for every change of lambda along the
  // output grid.
  std::vector<std::vector<std::pair<Index, double>>> lambda_changes_;
  std::vector<char> stored_;
};

}  // namespace popsim
