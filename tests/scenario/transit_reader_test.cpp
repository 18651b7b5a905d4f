// The transit-time keys of [delays]: the default law, per-pair overrides, empirical files and
// forbidden moves; what is wrong names the key (and the file's line).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "popsim/core/error.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/load.hpp"
#include "test_paths.hpp"

namespace popsim {
namespace {

Scenario read(const std::string& delays, const std::string& source = "s.toml") {
  return ScenarioDocument::from_text("[game]\nkind = \"rps\"\n[delays]\n" + delays, source).read();
}

// The message of the error reading or checking (problem only) the scenario.
std::string error_of(const std::string& delays, const std::string& source = "s.toml") {
  try {
    parse_scenario("[game]\nkind = \"rps\"\n[delays]\n" + delays, source, {}, {}, Uses::kProblem);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << delays;
  return "";
}

TEST(TransitReader, FixedByDefault) {
  const Delays d = read("kind = \"abs_diff\"\n").populations[0].delays;
  EXPECT_TRUE(d.all_fixed());
  EXPECT_TRUE(d.forbidden.empty());
  EXPECT_TRUE(d.pair_laws.empty());
}

TEST(TransitReader, DefaultLawAndOverrides) {
  const Delays d = read(R"(law = "erlang"
shape = 4
[[delays.pair]]
from = 0
to = 2
law = "lognormal"
cv = 0.5
[[delays.pair]]
from = 2
to = 0
shape = 9
)")
                       .populations[0]
                       .delays;
  EXPECT_EQ(d.law.family, TransitFamily::kErlang);
  EXPECT_EQ(d.law_of(0, 1).stages(), 4);
  EXPECT_EQ(d.law_of(0, 2).family, TransitFamily::kLognormal);
  EXPECT_DOUBLE_EQ(d.law_of(0, 2).cv, 0.5);
  // An override without `law` keeps the default family and changes its parameter.
  EXPECT_EQ(d.law_of(2, 0).family, TransitFamily::kErlang);
  EXPECT_EQ(d.law_of(2, 0).stages(), 9);
  EXPECT_DOUBLE_EQ(d.d(0, 2), 2.0);  // the means stay the matrix's
}

TEST(TransitReader, ForbiddenMoves) {
  const Delays d = read("forbidden = [[0, 2], [2, 0]]\n").populations[0].delays;
  EXPECT_FALSE(d.allowed(0, 2));
  EXPECT_FALSE(d.allowed(2, 0));
  EXPECT_TRUE(d.allowed(0, 1));
  EXPECT_NE(error_of("forbidden = [[0, 0]]\n").find("key 'delays.forbidden'"), std::string::npos);
  EXPECT_NE(error_of("forbidden = [[0, 3]]\n").find("numbered 0..2"), std::string::npos);
}

TEST(TransitReader, EmpiricalFilesRelativeToTheScenario) {
  const std::string dir = std::string(POPSIM_TEST_DATA) + "/transit/";
  const Delays samples =
      read("law = \"empirical\"\nfile = \"samples.csv\"\n", dir + "s.toml").populations[0].delays;
  ASSERT_TRUE(samples.law.empirical);
  EXPECT_EQ(samples.law.empirical->points, (std::vector<double>{0.5, 1.0, 1.0, 1.5}));
  const Delays bins =
      read("law = \"empirical\"\nfile = \"bins.csv\"\n", dir + "s.toml").populations[0].delays;
  ASSERT_TRUE(bins.law.empirical);
  EXPECT_TRUE(bins.law.empirical->histogram());
  const std::string missing =
      error_of("law = \"empirical\"\nfile = \"nope.csv\"\n", dir + "s.toml");
  EXPECT_NE(missing.find("key 'delays.file'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no such transit-time file"), std::string::npos) << missing;
}

TEST(TransitReader, ErrorsNameTheKeyAndLine) {
  const std::string shape = error_of("law = \"erlang\"\nshape = 0.5\n");
  EXPECT_NE(shape.find(":5: key 'delays.shape'"), std::string::npos) << shape;
  const std::string pair =
      error_of("[[delays.pair]]\nfrom = 0\nto = 1\nlaw = \"lognormal\"\ncv = -1\n");
  EXPECT_NE(pair.find(":8: key 'delays.pair[1].cv'"), std::string::npos) << pair;
  EXPECT_NE(error_of("law = \"weibull\"\n").find("allowed: fixed, exponential"), std::string::npos);
  EXPECT_NE(error_of("law = \"uniform\"\ncv = 0.5\n").find("parameter of lognormal"),
            std::string::npos);
  EXPECT_NE(error_of("[[delays.pair]]\nfrom = 1\nto = 1\nlaw = \"exponential\"\n")
                .find("delays.pair[1].from"),
            std::string::npos);
}

}  // namespace
}  // namespace popsim
