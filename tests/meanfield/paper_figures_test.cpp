// The paper's figures 1-3 (section IV) as the mean field reproduces them: fixed rates 1 and 0.5
// keep oscillating around the Nash equilibrium (1/3, 1/3, 1/3), the smaller rate with less
// amplitude and less in transit; Algorithm 1 cuts the rate and empties the transit.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"
#include "test_scenarios.hpp"

namespace popsim {
namespace {

struct Band {
  double min_dist = std::numeric_limits<double>::infinity(), max_dist = 0.0;
  double min_y = std::numeric_limits<double>::infinity(), max_y = 0.0;
};

// dist_ne and y over the rows with t >= from. The equilibrium of rps(1, 2) is known in closed
// form, so this does not depend on the game analysis.
Band band_after(const Trajectory& path, double from) {
  const Vector ne = Vector::Constant(3, 1.0 / 3.0);
  Band b;
  for (Index r = 0; r < path.rows(); ++r) {
    if (path.time(r) < from - 1e-9) continue;
    const double dist = (path.x(r) - ne).norm(), y = path.y(r).sum();
    b.min_dist = std::min(b.min_dist, dist);
    b.max_dist = std::max(b.max_dist, dist);
    b.min_y = std::min(b.min_y, y);
    b.max_y = std::max(b.max_y, y);
  }
  return b;
}

// Measured over t in [27, 30]: dist_ne in [0.178, 0.216], y in [0.112, 0.156].
TEST(PaperFigures, Fig1KeepsOscillating) {
  const MeanfieldResult r = solve_meanfield(testing::paper_scenario(1.0));
  const Band last = band_after(r.path, 27.0);
  EXPECT_GT(last.min_dist, 0.1);
  EXPECT_GT(last.min_y, 0.05);
  // Oscillating, not settled at some other point: the distance still swings.
  EXPECT_GT(last.max_dist - last.min_dist, 0.02);
}

// Measured over t in [27, 30]: dist_ne in [0.101, 0.108], y in [0.032, 0.044].
TEST(PaperFigures, Fig2OscillatesLessAndKeepsLessInTransit) {
  const Band fig1 = band_after(solve_meanfield(testing::paper_scenario(1.0)).path, 27.0);
  const Band fig2 = band_after(solve_meanfield(testing::paper_scenario(0.5)).path, 27.0);
  EXPECT_LT(fig2.max_dist, fig1.min_dist);
  EXPECT_LT(fig2.max_y, fig1.min_y);
  EXPECT_LT(fig2.max_y, 0.5 * fig1.max_y);
}

// Algorithm 1 with the paper's constants: one update in [0, 30], at t = 4, to about 1.85e-4;
// what was in transit arrives within d_max = 2 and the transit stays near 3.7e-5. Over long
// horizons x creeps towards the equilibrium (dist_ne 0.27 at t = 4, 0.13 at t = 2e4).
TEST(PaperFigures, Fig3CutsTheRateAndEmptiesTheTransit) {
  const MeanfieldResult r = solve_meanfield(testing::paper_fig3());
  ASSERT_EQ(r.lambda_updates.size(), 2u);
  EXPECT_LT(r.lambda_updates[1].lambda, 1e-3);
  const Band after = band_after(r.path, 6.0);
  EXPECT_LT(after.max_y, 1e-4);
  const Band before = band_after(r.path, 0.0);
  EXPECT_GT(before.max_y, 0.15);

  Scenario long_run = testing::paper_fig3(100000, 20000.0);
  long_run.time.output_step = 100.0;
  long_run.meanfield.step = 0.1;  // the delays 1 and 2 stay on the grid
  const Trajectory path = solve_meanfield(long_run).path;
  const Band late = band_after(path, 19000.0);
  EXPECT_LT(late.max_dist, 0.15);
  EXPECT_LT(late.max_y, 2e-5);
}

}  // namespace
}  // namespace popsim
