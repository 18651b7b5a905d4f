// tune-bench's metrics on a hand-made path.
#include "popsim/tuning/bench_metrics.hpp"

#include <gtest/gtest.h>

namespace popsim {
namespace {

BenchPath five_rows(double last_distance) {
  // Row 2 (t = 2) leaves the neighbourhood (distance 0.02 > 0.01); rows 3, 4 are inside.
  return {{0, 1, 2, 3, 4},
          {1.0, 0.005, 0.02, 0.005, last_distance},
          {0.1, 0.1, 0.0, 0.0, 0.0},
          {1.0, 1.0, 0.5, 0.5, 0.25}};
}

TEST(PathMetrics, ReachAndStay) {
  const PathMetrics m = path_metrics(five_rows(0.001), BenchThresholds{});
  EXPECT_TRUE(m.reached);
  EXPECT_DOUBLE_EQ(m.t_reach, 3.0);  // row 1 is inside too, but the path leaves again
  // Trapezoid up to t = 3: (0.1 + 0.1) / 2 + (0.1 + 0) / 2 + 0 = 0.15.
  EXPECT_DOUBLE_EQ(m.transit_integral, 0.15);
  EXPECT_DOUBLE_EQ(m.final_lambda, 0.25);
  EXPECT_DOUBLE_EQ(m.final_distance, 0.001);
}

TEST(PathMetrics, NotReachedReportsTheHorizon) {
  const PathMetrics m = path_metrics(five_rows(0.02), BenchThresholds{});
  EXPECT_FALSE(m.reached);
  EXPECT_DOUBLE_EQ(m.t_reach, 4.0);
  EXPECT_DOUBLE_EQ(m.transit_integral, 0.15);
}

TEST(PathMetrics, TransitThresholdCounts) {
  BenchPath path = five_rows(0.001);
  path.transit[4] = 0.002;  // above 1e-3 at the horizon: never stays inside
  EXPECT_FALSE(path_metrics(path, BenchThresholds{}).reached);
  EXPECT_TRUE(path_metrics(path, BenchThresholds{.distance = 0.01, .transit = 0.01}).reached);
}

}  // namespace
}  // namespace popsim
