#include "popsim/validate/meanfield_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"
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
