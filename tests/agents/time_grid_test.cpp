// The output and control grids of the agent simulators on one integer clock: a control tick and
// an output row at the same time are never reordered by the rounding of their two grids.
#include <gtest/gtest.h>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/time_grid.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

void expect_clock(double first, double second, std::int64_t first_ticks,
                  std::int64_t second_ticks) {
  const auto clock = common_clock(first, second);
  ASSERT_TRUE(clock) << first << " and " << second;
  EXPECT_EQ(clock->first_ticks, first_ticks) << first << " and " << second;
  EXPECT_EQ(clock->second_ticks, second_ticks) << first << " and " << second;
}

TEST(CommonClock, WholeRatiosAndFractions) {
  expect_clock(0.3, 0.1, 3, 1);  // 0.3 / 0.1 is 2.9999999999999996 in doubles
  expect_clock(0.1, 0.01, 10, 1);
  expect_clock(0.1, 0.03, 10, 3);  // base 0.01: every 10th and every 3rd tick
  expect_clock(0.01, 0.25, 1, 25);
  expect_clock(10.0, 0.1, 100, 1);
  // pi is 355 / 113 to 8e-8 and 103993 / 33102 to 2e-10, but to 1e-13 no fraction with a
  // denominator up to 10^4 comes close.
  EXPECT_FALSE(common_clock(0.1, 0.1 * 3.14159265358979));
  EXPECT_FALSE(common_clock(0.1, 0.1 / 3.14159265358979));
}

TEST(CommonClock, AControlTickAtAnOutputTimeComesFirstWhateverTheRounding) {
  // Output every 0.3, control every 0.1, lambda halved from t = 0.9 on: the row of output 3
  // (0.8999999999999999 = 3 * 0.3 on the output grid, 0.9 = 9 / 10 on the control grid) must
  // show the rate in force from that time on.
  Scenario s = testing::paper_fig1(1000, 3.0);
  s.time.output_step = 0.3;
  s.agents.control_step = 0.1;
  s.populations[0].rate = RateTableSpec{{{0.0, 1.0}, {0.9, 0.5}}};
  for (const AgentMethod method : {AgentMethod::kExact, AgentMethod::kTauLeap}) {
    s.agents.method = method;
    s.agents.tau = 0.05;
    Engine engine = stream(3, 0);
    const SimulationResult run = simulate_agents(s, s.agents, engine);
    ASSERT_EQ(run.path.rows(), 11);
    EXPECT_EQ(run.path.time(3), 3 * 0.3);  // the output grid's time, as the mean field's
    EXPECT_EQ(run.path.lambda(2), 1.0);
    EXPECT_EQ(run.path.lambda(3), 0.5) << method_name(method);
    ASSERT_EQ(run.lambda_updates.size(), 2u);
    EXPECT_EQ(run.lambda_updates[1].t, 0.9);  // observed at the control grid's time
  }
}

TEST(CommonClock, StepsWithoutACommonClockAreRefused) {
  Scenario s = testing::paper_fig1(1000, 3.0);
  s.agents.control_step = 0.1 * 3.14159265358979;
  Violations problems;
  check_agents(s, s.agents, problems);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.front().key, "agents.control_step");
  EXPECT_NE(problems.front().message.find("whole multiples of one step"), std::string::npos);
}

}  // namespace
}  // namespace popsim
