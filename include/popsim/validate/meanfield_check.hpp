// `popsim validate`: the agent simulation against the mean field. For each population size N,
// R replicates; per replicate the sup over the output grid of ||x_N(t) - x_mf(t)||_2 (in-game
// shares x only); their mean and 95% confidence interval; the error of the ensemble-mean path;
// and the least-squares slope of log(mean sup error) against log N. The theory gives errors of
// order N^(-1/2), so the check passes when the slope lies in [-0.65, -0.35] and the mean sup
// errors decrease strictly with N.
#pragma once

#include <string>
#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/core/types.hpp"
#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {

struct ValidationRow {
  Count N = 0;
  int replicates = 0;
  double sup_error_mean = 0.0;
  double sup_error_ci95 = 0.0;     // half-width of the two-sided 95% Student-t interval
  double mean_path_error = 0.0;    // sup_t ||mean_r x_r(t) - x_mf(t)||_2
  std::vector<double> sup_errors;  // per replicate, in index order
};

struct SlopeRange {
  double low = -0.65;
  double high = -0.35;
};

struct ValidationVerdict {
  double slope = 0.0;
  bool errors_decrease = false;
  bool slope_in_range = false;
  bool pass = false;
};

// Sorts the sizes ascending; throws InputError naming `option` unless there are at least two,
// all >= 1 and distinct.
std::vector<Count> validation_sizes(std::vector<Count> sizes, const std::string& option);
// Throws InputError naming `option` unless replicates >= 2 (an interval needs a spread).
void check_validation_replicates(int replicates, const std::string& option);

// Throws RuntimeFailure unless the store's output grid is the reference's (same rows, times
// equal up to rounding).
void check_same_grid(const ReplicateStore& store, const Trajectory& reference);

// sup over the grid of ||x_r(t) - x_ref(t)||_2 for replicate r.
double sup_error(const ReplicateStore& store, int replicate, const Trajectory& reference);
// sup over the grid of ||(1/R) sum_r x_r(t) - x_ref(t)||_2, the sum in index order.
double mean_path_error(const ReplicateStore& store, const Trajectory& reference);

// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom.
double student_t_975(int dof);

ValidationRow validation_row(Count N, const ReplicateStore& store, const Trajectory& reference);

// Ordinary least-squares slope of y against x (at least two distinct x).
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

// Rows in ascending N. The slope is fitted to log(sup_error_mean) against log N.
ValidationVerdict judge_validation(const std::vector<ValidationRow>& rows, SlopeRange range = {});

}  // namespace popsim
