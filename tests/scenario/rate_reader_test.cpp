// The [rate] keys of every policy: read into the policy they name, checked for range.
#include <gtest/gtest.h>

#include <string>

#include "popsim/analysis/rate_policy.hpp"
#include "popsim/core/error.hpp"
#include "popsim/scenario/load.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {
namespace {

Scenario with_rate(const std::string& rate) {
  return parse_scenario("[game]\nkind = \"rps\"\n[rate]\n" + rate, "test.toml");
}

TEST(RateLoader, EveryPolicyByName) {
  EXPECT_EQ(make_rate_policy(with_rate("policy = \"algorithm1-measured\"")).kind(),
            "algorithm1-measured");
  const RatePolicy step = make_rate_policy(with_rate("policy = \"step-down\"\ngamma = 0.25"));
  ASSERT_EQ(step.kind(), "step-down");
  const auto& rule = std::get<StepDown>(step.model());
  EXPECT_DOUBLE_EQ(rule.gamma, 0.25);
  EXPECT_DOUBLE_EQ(rule.period, 4.0);  // 2 d_max, d_max = 2 for abs_diff on 3 strategies
  EXPECT_DOUBLE_EQ(rule.rho, 0.25);
  const RatePolicy target = make_rate_policy(with_rate("policy = \"transit-target\""));
  EXPECT_DOUBLE_EQ(std::get<TransitTarget>(target.model()).period, 2.0);  // d_max
  const RatePolicy schedule =
      make_rate_policy(with_rate("policy = \"schedule\"\nlambda = 0.5\ntau = 3\npower = 2"));
  EXPECT_DOUBLE_EQ(std::get<PowerSchedule>(schedule.model()).at(3.0), 0.5 / 4.0);
  const RatePolicy table =
      make_rate_policy(with_rate("policy = \"table\"\ntable = [[0, 0.5], [10, 0.1]]"));
  EXPECT_DOUBLE_EQ(table.lambda(), 0.5);
}

TEST(RateLoader, RangesAndForeignKeys) {
  EXPECT_THROW(with_rate("policy = \"step-down\"\ngamma = 1.0"), InputError);
  EXPECT_THROW(with_rate("policy = \"step-down\"\ndelta = 0.2"), InputError);  // not its key
  EXPECT_THROW(with_rate("policy = \"transit-target\"\nup = 0.5"), InputError);
  EXPECT_THROW(with_rate("policy = \"schedule\"\ntau = 0"), InputError);
  EXPECT_THROW(with_rate("policy = \"table\"\ntable = [[1, 0.5]]"), InputError);  // t_0 != 0
  EXPECT_THROW(with_rate("policy = \"table\"\ntable = [[0, 1], [0, 0.5]]"), InputError);
  EXPECT_THROW(with_rate("policy = \"algorithm1-measured\"\nsafety = 0.5"), InputError);
  try {
    with_rate("policy = \"step-down\"\nfactor = 2");
    FAIL() << "factor = 2 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "rate.factor");
    EXPECT_EQ(e.where().line, 5);
  }
}

}  // namespace
}  // namespace popsim
