// `popsim validate`: the agent simulation against the mean field. For each population size N,
// R replicates; per replicate the sup over the output grid of ||x_N(t) - x_mf(t)||_2 (in-game
// shares x only); their mean and 95% confidence interval; the error of the ensemble-mean path;
// and the least-squares slope of log(mean sup error) against log N with its 95% interval. The
// theory gives errors of order N^(-1/2); the verdict (judge_validation) decides with the
// interval, so that noise alone neither passes nor fails a run: pass, fail, or inconclusive
// when the replicates are too few to tell.
#pragma once

#include <string>
#include <string_view>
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

enum class VerdictOutcome { kPass, kFail, kInconclusive };

struct ValidationVerdict {
  double slope = 0.0;
  double slope_ci_low = 0.0, slope_ci_high = 0.0;  // its 95% interval
  bool errors_decrease = false;                    // strictly, from each N to the next
  bool decrease_beyond_noise = false;              // each step down by more than its 95% noise
  bool increase_beyond_noise = false;              // some step up by more than its 95% noise
  bool slope_in_range = false;                     // the point estimate
  VerdictOutcome outcome = VerdictOutcome::kFail;
  std::string reason;  // one sentence: why this outcome
  bool pass = false;   // outcome == kPass
};

// "pass", "fail" or "inconclusive".
std::string_view outcome_name(VerdictOutcome outcome);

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

// Half-width of the 95% interval of the least-squares slope of log(sup_error_mean) against
// log N, by the delta method: log m_k has standard error se_k / m_k (se_k = sd_k / sqrt(R_k)),
// the slope is sum c_k log m_k with c_k = (x_k - mean x) / S_xx, so its variance is
// sum c_k^2 (se_k / m_k)^2; times Student's t with min R_k - 1 degrees of freedom.
double slope_ci_half_width(const std::vector<ValidationRow>& rows);

// Rows in ascending N, each with its sup_errors. The slope is fitted to log(sup_error_mean)
// against log N; with its 95% interval [lo, hi]:
//   fail          when [lo, hi] misses the range (the data exclude the N^(-1/2) law within
//                 its tolerance), or the error grows from one N to the next beyond noise;
//   inconclusive  when [lo, hi] is wider than the range itself, or an error falls from one N to
//                 the next by less than noise (t_975 sqrt(se_k^2 + se_k+1^2)): more replicates;
//   pass          otherwise: [lo, hi] meets the range and is precise, the errors fall.
ValidationVerdict judge_validation(const std::vector<ValidationRow>& rows, SlopeRange range = {});

}  // namespace popsim
