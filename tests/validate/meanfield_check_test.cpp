#include "popsim/validate/meanfield_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/io/validation_csv.hpp"

namespace popsim {
namespace {

Vector vec(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}

// Reference x(t) = (0.5 + 0.1 t, 0.5 - 0.1 t) on t = 0, 0.5, 1.
Trajectory reference_path() {
  Trajectory path(2);
  for (int k = 0; k < 3; ++k) {
    const double t = 0.5 * k;
    path.append(t, vec(0.5 + 0.1 * t, 0.5 - 0.1 * t), vec(0.0, 0.0), 1.0);
  }
  return path;
}

// The reference shifted by `offset(row)` in x1 only.
template <class Offset>
Trajectory shifted(Offset offset) {
  const Trajectory ref = reference_path();
  Trajectory path(2);
  for (Index row = 0; row < ref.rows(); ++row)
    path.append(ref.time(row), ref.x(row) + vec(offset(row), 0.0), ref.y(row), 1.0);
  return path;
}

TEST(Validate, ErrorsOfATinyEnsembleByHand) {
  ReplicateStore store(2);
  // Replicate 0: x1 off by 0.03, 0.04, 0 -> sup 0.04. Replicate 1: off by -0.01, 0.02, 0.06.
  store.put(0, shifted([](Index row) { return row == 0 ? 0.03 : row == 1 ? 0.04 : 0.0; }));
  store.put(1, shifted([](Index row) { return row == 0 ? -0.01 : row == 1 ? 0.02 : 0.06; }));
  const ValidationRow row = validation_row(1000, store, reference_path());
  // 1e-12: a few roundings of numbers of order 1.
  EXPECT_NEAR(row.sup_errors[0], 0.04, 1e-12);
  EXPECT_NEAR(row.sup_errors[1], 0.06, 1e-12);
  EXPECT_NEAR(row.sup_error_mean, 0.05, 1e-12);
  // sd = sqrt(2 * 0.01^2) = 0.01 sqrt 2; half-width t_{0.975,1} sd / sqrt 2 = 12.7062 * 0.01.
  EXPECT_NEAR(row.sup_error_ci95, 12.706204736174707 * 0.01, 1e-9);
  // Mean path offsets 0.01, 0.03, 0.03 -> 0.03.
  EXPECT_NEAR(row.mean_path_error, 0.03, 1e-12);
}

TEST(Validate, StudentQuantilesAndSlope) {
  EXPECT_NEAR(student_t_975(31), 2.0395134463964077, 1e-12);  // tables: 2.0395
  EXPECT_NEAR(student_t_975(100000), 1.959963984540054, 1e-4);
  EXPECT_NEAR(least_squares_slope({0.0, 1.0, 2.0}, {1.0, 3.2, 4.8}), 1.9, 1e-12);
}

TEST(Validate, GridMismatchIsAFailure) {
  ReplicateStore store(2);
  Trajectory two_rows(2);
  two_rows.append(0.0, vec(0.5, 0.5), vec(0.0, 0.0), 1.0);
  two_rows.append(0.5, vec(0.5, 0.5), vec(0.0, 0.0), 1.0);
  store.put(0, two_rows);
  store.put(1, two_rows);
  EXPECT_THROW(validation_row(10, store, reference_path()), RuntimeFailure);
}

// Gaussian noise of sd `scale` on every x entry (Box-Muller from the replicate's stream).
Trajectory noisy(Engine& engine, double scale) {
  return shifted([&](Index) {
    const double u = uniform01(engine), v = uniform01(engine);
    return scale * std::sqrt(-2.0 * std::log1p(-u)) * std::cos(6.283185307179586 * v);
  });
}

std::vector<ValidationRow> synthetic_rows(double exponent) {
  std::vector<ValidationRow> rows;
  for (Count n : {100, 1000, 10000}) {
    const double scale = std::pow(static_cast<double>(n), exponent);
    const ReplicateStore store =
        run_ensemble(32, 2, 5, [&](Engine& engine, int) { return noisy(engine, scale); });
    rows.push_back(validation_row(n, store, reference_path()));
  }
  return rows;
}

TEST(Validate, NoiseOfOrderOneOverRootNPasses) {
  const ValidationVerdict verdict = judge_validation(synthetic_rows(-0.5));
  // The slope of the means of 32 sup errors is -0.5 up to their sampling error (a few percent
  // per point, spread over two decades): 0.1 is several times that and still inside the band.
  EXPECT_NEAR(verdict.slope, -0.5, 0.1);
  EXPECT_TRUE(verdict.errors_decrease);
  EXPECT_TRUE(verdict.pass);
}

TEST(Validate, NoiseThatDoesNotShrinkFails) {
  const ValidationVerdict verdict = judge_validation(synthetic_rows(0.0));
  EXPECT_NEAR(verdict.slope, 0.0, 0.1);
  EXPECT_FALSE(verdict.pass);
  // Too fast a decay is as wrong as none.
  EXPECT_FALSE(judge_validation(synthetic_rows(-1.0)).pass);
}

// A row with the given per-replicate sup errors (mean and interval as validation_row computes).
ValidationRow row_of(Count N, const std::vector<double>& errors) {
  ValidationRow row;
  row.N = N;
  row.replicates = static_cast<int>(errors.size());
  row.sup_errors = errors;
  std::vector<double> copy = errors;
  const Summary summary = summarize(copy);
  row.sup_error_mean = summary.mean;
  row.sup_error_ci95 = student_t_975(row.replicates - 1) * summary.sd /
                       std::sqrt(static_cast<double>(row.replicates));
  return row;
}

// R errors of mean m and coefficient of variation cv: m (1 +- cv sqrt((R-1)/R)), alternating.
std::vector<double> spread(double m, double cv, int R) {
  std::vector<double> errors;
  const double step = cv * std::sqrt(static_cast<double>(R - 1) / static_cast<double>(R));
  for (int r = 0; r < R; ++r) errors.push_back(m * (1.0 + (r % 2 == 0 ? step : -step)));
  return errors;
}

TEST(Verdict, ASlopeOutsideTheRangeWhoseIntervalMeetsItPasses) {
  // 8 replicates at N = 10^5, 10^6 with a slope of -0.664 (a correct simulator's noise) and a
  // 20% spread: se / m = 0.2 / sqrt 8 per point, var(slope) = 2 (0.0707 / ln 10)^2, half-width
  // t_7 * 0.0434 = 0.103: the interval [-0.767, -0.561] meets [-0.65, -0.35] and is narrower.
  const double ratio = std::pow(10.0, -0.664);
  const std::vector<ValidationRow> rows{row_of(100000, spread(0.01, 0.2, 8)),
                                        row_of(1000000, spread(0.01 * ratio, 0.2, 8))};
  const ValidationVerdict verdict = judge_validation(rows);
  EXPECT_NEAR(verdict.slope, -0.664, 1e-12);
  EXPECT_FALSE(verdict.slope_in_range);
  const double half = student_t_975(7) * std::sqrt(2.0) * (0.2 / std::sqrt(8.0)) / std::log(10.0);
  EXPECT_NEAR(verdict.slope_ci_low, -0.664 - half, 1e-12);
  EXPECT_NEAR(verdict.slope_ci_high, -0.664 + half, 1e-12);
  EXPECT_EQ(verdict.outcome, VerdictOutcome::kPass) << verdict.reason;
  EXPECT_TRUE(verdict.pass);
}

TEST(Verdict, TooFewReplicatesAreInconclusive) {
  // Two replicates: t_1 = 12.7, the interval spans several units of slope.
  const std::vector<ValidationRow> rows{row_of(1000, spread(0.02, 0.3, 2)),
                                        row_of(10000, spread(0.0063, 0.3, 2))};
  const ValidationVerdict verdict = judge_validation(rows);
  EXPECT_EQ(verdict.outcome, VerdictOutcome::kInconclusive) << verdict.reason;
  EXPECT_NE(verdict.reason.find("more replicates"), std::string::npos) << verdict.reason;
  EXPECT_FALSE(verdict.pass);
}

TEST(Verdict, AnErrorThatGrowsBeyondNoiseFails) {
  // 32 replicates with a 10% spread; the middle size's error is twice the first's.
  const std::vector<ValidationRow> rows{row_of(1000, spread(0.02, 0.1, 32)),
                                        row_of(10000, spread(0.04, 0.1, 32)),
                                        row_of(100000, spread(0.002, 0.1, 32))};
  const ValidationVerdict verdict = judge_validation(rows);
  EXPECT_TRUE(verdict.increase_beyond_noise);
  EXPECT_EQ(verdict.outcome, VerdictOutcome::kFail) << verdict.reason;
  EXPECT_NE(verdict.reason.find("grows beyond noise from N = 1000 to 10000"), std::string::npos)
      << verdict.reason;
}

TEST(Verdict, AnErrorThatFallsWithinNoiseIsInconclusive) {
  // Sizes 1000 and 1100 (10% apart): the N^(-1/2) fall of 4.7% is below the noise of 16
  // replicates with a 30% spread, and the interval of the slope is wide.
  const std::vector<ValidationRow> rows{row_of(1000, spread(0.02, 0.3, 16)),
                                        row_of(1100, spread(0.02 / std::sqrt(1.1), 0.3, 16))};
  const ValidationVerdict verdict = judge_validation(rows);
  EXPECT_FALSE(verdict.decrease_beyond_noise);
  EXPECT_EQ(verdict.outcome, VerdictOutcome::kInconclusive) << verdict.reason;
}

// The delta-method interval is a 95% interval: over 400 synthetic validations with a true
// slope of -0.5 and lognormal sup errors (sigma 0.3, 12 replicates, N = 10^3, 10^4, 10^5) it
// covers -0.5 in 95% of them up to sampling: binomial sd sqrt(0.95 0.05 / 400) = 0.011, and
// the delta method's own approximation at a 9% standard error per point is within a percent or
// two; [0.91, 0.99] is 0.95 +- 3.6 sd.
TEST(Verdict, TheSlopeIntervalCoversTheTrueSlopeAbout95PercentOfTheTime) {
  Engine engine = stream(41, 0);
  const auto normal = [&] {
    const double u = uniform01(engine), v = uniform01(engine);
    return std::sqrt(-2.0 * std::log1p(-u)) * std::cos(6.283185307179586 * v);
  };
  int covered = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<ValidationRow> rows;
    for (Count N : {1000, 10000, 100000}) {
      std::vector<double> errors;
      for (int r = 0; r < 12; ++r)
        errors.push_back(std::pow(static_cast<double>(N), -0.5) * std::exp(0.3 * normal()));
      rows.push_back(row_of(N, errors));
    }
    const ValidationVerdict verdict = judge_validation(rows);
    covered += verdict.slope_ci_low <= -0.5 && -0.5 <= verdict.slope_ci_high ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / trials;
  EXPECT_GE(coverage, 0.91);
  EXPECT_LE(coverage, 0.99);
}

TEST(Validate, CsvAndSizes) {
  ValidationRow row;
  row.N = 1000;
  row.replicates = 32;
  row.sup_error_mean = 0.25;
  row.sup_error_ci95 = 0.125;
  row.mean_path_error = 0.5;
  EXPECT_EQ(validation_csv({row}),
            "N,replicates,sup_error_mean,sup_error_ci95,mean_path_error\n1000,32,0.25,0.125,0.5\n");
  EXPECT_EQ(validation_sizes({10000, 1000}, "--N"), (std::vector<Count>{1000, 10000}));
  EXPECT_THROW(validation_sizes({1000}, "--N"), InputError);
  EXPECT_THROW(validation_sizes({1000, 1000}, "--N"), InputError);
  EXPECT_THROW(validation_sizes({0, 1000}, "--N"), InputError);
  EXPECT_THROW(check_validation_replicates(1, "--replicates"), InputError);
}

}  // namespace
}  // namespace popsim
