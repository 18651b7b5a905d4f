// Numbers on the command line read as a scenario file reads them.
#include "popsim/scenario/number_text.hpp"

#include <gtest/gtest.h>

namespace popsim {
namespace {

TEST(NumberText, WholeNumbers) {
  EXPECT_EQ(parse_whole_number("1000"), 1000);
  EXPECT_EQ(parse_whole_number("1_000"), 1000);
  EXPECT_EQ(parse_whole_number("1e3"), 1000);
  EXPECT_EQ(parse_whole_number("0x3e8"), 1000);
  EXPECT_FALSE(parse_whole_number("1.5"));
  EXPECT_FALSE(parse_whole_number("1e3,1e4"));
  EXPECT_FALSE(parse_whole_number("1\nx = 2"));
}

TEST(NumberText, RealNumbers) {
  EXPECT_EQ(parse_real_number("0.25"), 0.25);
  EXPECT_EQ(parse_real_number("2.5e-1"), 0.25);
  EXPECT_EQ(parse_real_number("1"), 1.0);
  EXPECT_EQ(parse_real_number("-3"), -3.0);
  EXPECT_FALSE(parse_real_number("nan"));
  EXPECT_FALSE(parse_real_number("inf"));
  EXPECT_FALSE(parse_real_number("1/4"));
  EXPECT_FALSE(parse_real_number(".5"));  // TOML wants a digit before the point
  EXPECT_FALSE(parse_real_number("\"0.25\""));
  EXPECT_FALSE(parse_real_number(""));
}

}  // namespace
}  // namespace popsim
