// A recorded path: at each output time the in-game shares x, the shares in transit to each
// strategy y (y_i = sum_j y_ji) and the rate in force of each population. Derived columns (y,
// storage, dist_ne) are computed when written, from these (analysis/quantities.hpp).
#pragma once

#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

class Trajectory {
 public:
  explicit Trajectory(Index strategies = 0, int populations = 1)
      : n_(strategies), populations_(populations) {}

  void reserve(Index rows) { values_.reserve(static_cast<std::size_t>(rows * stride())); }
  // `lambda` holds one rate per population.
  void append(Time t, const Vector& x, const Vector& y_to, const double* lambda) {
    times_.push_back(t);
    values_.insert(values_.end(), x.data(), x.data() + n_);
    values_.insert(values_.end(), y_to.data(), y_to.data() + n_);
    values_.insert(values_.end(), lambda, lambda + populations_);
  }
  void append(Time t, const Vector& x, const Vector& y_to, double lambda) {
    append(t, x, y_to, &lambda);
  }

  Index strategies() const { return n_; }
  int populations() const { return populations_; }
  Index rows() const { return static_cast<Index>(times_.size()); }
  Time time(Index r) const { return times_[static_cast<std::size_t>(r)]; }
  Eigen::Map<const Vector> x(Index r) const { return {row(r), n_}; }
  Eigen::Map<const Vector> y(Index r) const { return {row(r) + n_, n_}; }
  double lambda(Index r, int population = 0) const { return row(r)[2 * n_ + population]; }

  // The storage: row r is x_1..x_n, y_1..y_n, lambda_1..lambda_P (stride 2n + P).
  Index stride() const { return 2 * n_ + populations_; }
  const double* data() const { return values_.data(); }
  const std::vector<Time>& times() const { return times_; }

  // The buffers themselves, for views without copies (the Python module's numpy arrays): the
  // times, and rows of stride() values.
  const Time* times_data() const { return times_.data(); }
  const double* values_data() const { return values_.data(); }

 private:
  const double* row(Index r) const { return values_.data() + r * stride(); }

  Index n_;
  int populations_;
  std::vector<Time> times_;
  std::vector<double> values_;
};

}  // namespace popsim
