// The sweep metrics on hand-made paths whose numbers can be worked out on paper.
#include "popsim/tuning/sweep_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace popsim {
namespace {

// t = 0..8; the distance falls into the neighbourhood at t = 6 and stays; the transit share is
// 0.4 at t = 0 and 0 from t = 2 on; lambda is halved at t = 4.
BenchPath falling_path() {
  return {{0, 1, 2, 3, 4, 5, 6, 7, 8},
          {0.5, 0.3, 0.2, 0.1, 0.05, 0.02, 0.008, 0.004, 0.006},
          {0.4, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
          {1.0, 1.0, 1.0, 1.0, 0.5, 0.5, 0.5, 0.5, 0.5}};
}

TEST(SweepMetrics, OnePath) {
  const OnePathMetrics m = one_path_metrics(falling_path(), SweepMetricOptions{});
  // Trapezoids: (0.4 + 0.2) / 2 + (0.2 + 0) / 2 = 0.4 over T = 8.
  EXPECT_DOUBLE_EQ(m.transit_average, 0.05);
  EXPECT_TRUE(m.reached);
  EXPECT_DOUBLE_EQ(m.t_reach, 6.0);
  // The last quarter, t = 6, 7, 8 (its first row included): 0.008 - 0.004.
  EXPECT_DOUBLE_EQ(m.tail_amplitude, 0.004);
  EXPECT_DOUBLE_EQ(m.final_lambda, 0.5);
}

TEST(SweepMetrics, TailIsAFractionOfTheHorizon) {
  SweepMetricOptions options;
  options.tail = 0.5;  // t = 4..8: 0.05 - 0.004
  EXPECT_DOUBLE_EQ(one_path_metrics(falling_path(), options).tail_amplitude, 0.046);
  options.tail = 1.0;  // the whole path: 0.5 - 0.004
  EXPECT_DOUBLE_EQ(one_path_metrics(falling_path(), options).tail_amplitude, 0.496);
}

TEST(SweepMetrics, NeverReachedGivesTheHorizon) {
  SweepMetricOptions options;
  options.near.distance = 0.001;
  const OnePathMetrics m = one_path_metrics(falling_path(), options);
  EXPECT_FALSE(m.reached);
  EXPECT_DOUBLE_EQ(m.t_reach, 8.0);
}

TEST(SweepMetrics, NoEquilibriumKnown) {
  BenchPath path = falling_path();
  for (double& d : path.distance) d = std::nan("");
  const OnePathMetrics m = one_path_metrics(path, SweepMetricOptions{});
  EXPECT_FALSE(m.reached);
  EXPECT_DOUBLE_EQ(m.t_reach, 8.0);
  EXPECT_TRUE(std::isnan(m.tail_amplitude));
  EXPECT_DOUBLE_EQ(m.transit_average, 0.05);
}

TEST(SweepMetrics, OverReplicatesMeanSdAndInterval) {
  OnePathMetrics a, b, c;
  a.transit_average = 1.0;
  b.transit_average = 2.0;
  c.transit_average = 3.0;
  a.reached = true;
  c.reached = true;
  const PointMetrics m = point_metrics({a, b, c});
  EXPECT_EQ(m.paths, 3);
  EXPECT_EQ(m.reached, 2);
  EXPECT_DOUBLE_EQ(m.transit_average.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.transit_average.sd, 1.0);
  // Student's t with 2 degrees of freedom, 0.975 quantile 4.302652729911275, times 1 / sqrt(3).
  EXPECT_NEAR(m.transit_average.ci95, 4.302652729911275 / std::sqrt(3.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.final_lambda.sd, 0.0);
}

TEST(SweepMetrics, OneReplicateHasNoSdNorInterval) {
  OnePathMetrics one;
  one.t_reach = 4.0;
  const PointMetrics m = point_metrics({one});
  EXPECT_DOUBLE_EQ(m.t_reach.mean, 4.0);
  EXPECT_TRUE(std::isnan(m.t_reach.sd));
  EXPECT_TRUE(std::isnan(m.t_reach.ci95));
}

}  // namespace
}  // namespace popsim
