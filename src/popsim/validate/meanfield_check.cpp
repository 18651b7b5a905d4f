#include "popsim/validate/meanfield_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/statistics.hpp"

namespace popsim {

std::vector<Count> validation_sizes(std::vector<Count> sizes, const std::string& option) {
  const InputLocation where{"command line", 0, option};
  std::sort(sizes.begin(), sizes.end());
  if (sizes.size() < 2)
    throw InputError(where, "a slope needs at least two population sizes, e.g. 1000,10000");
  if (sizes.front() < 1) throw InputError(where, "population sizes must be at least 1");
  if (std::adjacent_find(sizes.begin(), sizes.end()) != sizes.end())
    throw InputError(where, "population sizes must be distinct");
  return sizes;
}

void check_validation_replicates(int replicates, const std::string& option) {
  if (replicates < 2)
    throw InputError(InputLocation{"command line", 0, option},
                     "validate needs at least 2 replicates for a confidence interval, got " +
                         std::to_string(replicates));
}

void check_same_grid(const ReplicateStore& store, const Trajectory& reference) {
  bool same = store.rows() == reference.rows() && store.strategies() == reference.strategies();
  for (Index row = 0; same && row < store.rows(); ++row)
    same =
        std::abs(store.time(row) - reference.time(row)) <= 1e-9 * (1.0 + std::abs(store.time(row)));
  if (!same)
    throw RuntimeFailure(fmt::format(
        "validate: the agents' output grid ({} rows) differs from the mean field's ({} rows)",
        store.rows(), reference.rows()));
}

double sup_error(const ReplicateStore& store, int replicate, const Trajectory& reference) {
  double sup = 0.0;
  for (Index row = 0; row < store.rows(); ++row) {
    const Eigen::Map<const Vector> x(store.x(replicate, row), store.strategies());
    sup = std::max(sup, (x - reference.x(row)).norm());
  }
  return sup;
}

double mean_path_error(const ReplicateStore& store, const Trajectory& reference) {
  double sup = 0.0;
  Vector mean(store.strategies());
  for (Index row = 0; row < store.rows(); ++row) {
    mean.setZero();
    for (int r = 0; r < store.replicates(); ++r)
      mean += Eigen::Map<const Vector>(store.x(r, row), store.strategies());
    mean /= static_cast<double>(store.replicates());
    sup = std::max(sup, (mean - reference.x(row)).norm());
  }
  return sup;
}

double student_t_975(int dof) {
  return boost::math::quantile(boost::math::students_t(static_cast<double>(dof)), 0.975);
}

ValidationRow validation_row(Count N, const ReplicateStore& store, const Trajectory& reference) {
  check_same_grid(store, reference);
  ValidationRow row;
  row.N = N;
  row.replicates = store.replicates();
  for (int r = 0; r < store.replicates(); ++r)
    row.sup_errors.push_back(sup_error(store, r, reference));
  std::vector<double> errors = row.sup_errors;
  const Summary summary = summarize(errors);
  row.sup_error_mean = summary.mean;
  row.sup_error_ci95 = row.replicates > 1 ? student_t_975(row.replicates - 1) * summary.sd /
                                                std::sqrt(static_cast<double>(row.replicates))
                                          : 0.0;
  row.mean_path_error = mean_path_error(store, reference);
  return row;
}

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double count = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k], my += y[k];
  mx /= count;
  my /= count;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxy / sxx;
}

std::string_view outcome_name(VerdictOutcome outcome) {
  switch (outcome) {
    case VerdictOutcome::kPass:
      return "pass";
    case VerdictOutcome::kInconclusive:
      return "inconclusive";
    default:
      return "fail";
  }
}

namespace {

// The standard error of a row's mean sup error, sd / sqrt(R).
double standard_error(const ValidationRow& row) {
  std::vector<double> errors = row.sup_errors;
  return summarize(errors).sd / std::sqrt(static_cast<double>(errors.size()));
}

int fewest_replicates(const std::vector<ValidationRow>& rows) {
  int fewest = rows.front().replicates;
  for (const ValidationRow& row : rows) fewest = std::min(fewest, row.replicates);
  return fewest;
}

}  // namespace

double slope_ci_half_width(const std::vector<ValidationRow>& rows) {
  double mean_x = 0.0;
  for (const ValidationRow& row : rows) mean_x += std::log(static_cast<double>(row.N));
  mean_x /= static_cast<double>(rows.size());
  double sxx = 0.0;
  for (const ValidationRow& row : rows)
    sxx += std::pow(std::log(static_cast<double>(row.N)) - mean_x, 2);
  double variance = 0.0;
  for (const ValidationRow& row : rows) {
    const double c = (std::log(static_cast<double>(row.N)) - mean_x) / sxx;
    variance += c * c * std::pow(standard_error(row) / row.sup_error_mean, 2);
  }
  return student_t_975(fewest_replicates(rows) - 1) * std::sqrt(variance);
}

ValidationVerdict judge_validation(const std::vector<ValidationRow>& rows, SlopeRange range) {
  std::vector<double> log_n, log_error;
  ValidationVerdict verdict;
  verdict.errors_decrease = true;
  verdict.decrease_beyond_noise = true;
  const double t = student_t_975(fewest_replicates(rows) - 1);
  std::string growth, stall;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    log_n.push_back(std::log(static_cast<double>(rows[k].N)));
    log_error.push_back(std::log(rows[k].sup_error_mean));
    if (k == 0) continue;
    const double fall = rows[k - 1].sup_error_mean - rows[k].sup_error_mean;
    const double noise = t * std::hypot(standard_error(rows[k - 1]), standard_error(rows[k]));
    if (!(fall > 0.0)) verdict.errors_decrease = false;
    if (!(fall > noise)) {
      verdict.decrease_beyond_noise = false;
      if (stall.empty()) stall = fmt::format("N = {} to {}", rows[k - 1].N, rows[k].N);
    }
    if (-fall > noise) {
      verdict.increase_beyond_noise = true;
      if (growth.empty()) growth = fmt::format("N = {} to {}", rows[k - 1].N, rows[k].N);
    }
  }
  verdict.slope = least_squares_slope(log_n, log_error);
  const double half = slope_ci_half_width(rows);
  verdict.slope_ci_low = verdict.slope - half;
  verdict.slope_ci_high = verdict.slope + half;
  verdict.slope_in_range = verdict.slope >= range.low && verdict.slope <= range.high;
  const std::string interval = fmt::format("the slope's 95% interval [{:.3f}, {:.3f}]",
                                           verdict.slope_ci_low, verdict.slope_ci_high);
  if (!(verdict.slope_ci_high >= range.low && verdict.slope_ci_low <= range.high)) {
    verdict.outcome = VerdictOutcome::kFail;
    verdict.reason = fmt::format("{} misses [{}, {}]", interval, range.low, range.high);
  } else if (verdict.increase_beyond_noise) {
    verdict.outcome = VerdictOutcome::kFail;
    verdict.reason = fmt::format("the error grows beyond noise from {}", growth);
  } else if (!(2.0 * half <= range.high - range.low)) {
    verdict.outcome = VerdictOutcome::kInconclusive;
    verdict.reason =
        fmt::format("{} is wider than [{}, {}]: more replicates", interval, range.low, range.high);
  } else if (!verdict.decrease_beyond_noise) {
    verdict.outcome = VerdictOutcome::kInconclusive;
    verdict.reason =
        fmt::format("the error falls by less than its noise from {}: more replicates", stall);
  } else {
    verdict.outcome = VerdictOutcome::kPass;
    verdict.reason = fmt::format("{} meets [{}, {}] and the error falls beyond noise", interval,
                                 range.low, range.high);
  }
  verdict.pass = verdict.outcome == VerdictOutcome::kPass;
  return verdict;
}

}  // namespace popsim
