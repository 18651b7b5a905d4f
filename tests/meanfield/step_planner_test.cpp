#include "popsim/meanfield/detail/step_planner.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "popsim/core/error.hpp"

namespace popsim {
namespace {

std::vector<Time> step_ends(StepPlanner& planner, std::vector<Time>* outputs = nullptr) {
  std::vector<Time> ends;
  while (!planner.finished()) {
    const Time t = planner.planned_end();
    Time out = 0.0;
    if (planner.advance(t, out) && outputs) outputs->push_back(out);
    ends.push_back(t);
  }
  return ends;
}

TEST(UniformGrid, TimesAreTheDecimalsAUserWrote) {
  EXPECT_EQ(grid_time(3, 0.1), 0.3);  // 3 * 0.1 would be 0.30000000000000004
  EXPECT_EQ(grid_time(7, 0.01), 0.07);
  EXPECT_EQ(grid_time(300, 0.1), 30.0);
  EXPECT_EQ(grid_time(3, 0.3), 3 * 0.3);  // 1 / 0.3 is no integer: plain product
}

TEST(StepPlanner, OutputRowsAtEveryOutputStepUpToTheHorizon) {
  StepPlanner planner(0.01, 0.1, 30.0, 1e-11);
  std::vector<Time> outputs;
  const auto ends = step_ends(planner, &outputs);
  EXPECT_EQ(ends.size(), 3000u);
  ASSERT_EQ(outputs.size(), 300u);  // plus the row at t = 0, which the solver writes itself
  for (std::size_t m = 0; m < outputs.size(); ++m)
    EXPECT_EQ(outputs[m], static_cast<double>(m + 1) / 10.0);
  EXPECT_EQ(planner.outputs(), 301);
}

TEST(StepPlanner, BreakpointsSplitStepsAndNearlyEqualOnesMerge) {
  StepPlanner planner(0.01, 0.05, 0.05, 1e-11);
  planner.add_breakpoint(0.015);
  planner.add_breakpoint(0.015 + 1e-13);  // the same time reached by another sum
  planner.add_breakpoint(0.03 - 1e-12);   // a grid point, up to rounding: lands on the grid
  planner.add_breakpoint(7.0);            // beyond the end: ignored
  const std::vector<Time> expected = {0.01, 0.015, 0.02, 0.03, 0.04, 0.05};
  EXPECT_EQ(step_ends(planner), expected);
}

TEST(StepPlanner, OutputTimesThatAreNotOnTheStepGrid) {
  StepPlanner planner(0.04, 0.1, 0.2, 1e-11);
  const std::vector<Time> expected = {0.04, 0.08, 0.1, 0.12, 0.16, 0.2};
  EXPECT_EQ(step_ends(planner), expected);
}

TEST(StepPlanner, RejectsSteps) {
  EXPECT_THROW(StepPlanner(0.0, 0.1, 1.0, 1e-11), InputError);
  EXPECT_THROW(StepPlanner(0.01, -0.1, 1.0, 1e-11), InputError);
  EXPECT_THROW(StepPlanner(0.01, 0.1, std::nan(""), 1e-11), InputError);
}

}  // namespace
}  // namespace popsim
