#include "popsim/scenario/sweep.hpp"

#include <gtest/gtest.h>

#include "popsim/core/error.hpp"

namespace popsim {
namespace {

TEST(Sweep, ParsesKeyAndValues) {
  const SweepAxis axis = parse_sweep("agents.N=1000, 10000,100000");
  EXPECT_EQ(axis.key, "agents.N");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"1000", "10000", "100000"}));
}

TEST(Sweep, CommasInsideArraysAndStringsDoNotSplit) {
  const SweepAxis axis = parse_sweep("initial.x=[0.5, 0.5],[0.9,0.1]");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"[0.5, 0.5]", "[0.9,0.1]"}));
  EXPECT_EQ(parse_sweep("name=\"a,b\",'c'").values, (std::vector<std::string>{"\"a,b\"", "'c'"}));
}

TEST(Sweep, BadSweepsNameTheOption) {
  for (const char* bad : {"agents.N", "=1,2", "agents.N=", "agents.N=1,,2", "agents.N=1,1",
                          "initial.x=[0.5,0.5", "name=\"open"}) {
    try {
      parse_sweep(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, "--sweep") << bad;
    }
  }
}

TEST(Sweep, CartesianProductLastAxisFastest) {
  const auto points = expand_sweep(
      {parse_sweep("agents.N=100,1000"), parse_sweep("protocol.kind=\"smith\",\"bnn\",\"logit\"")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].folder, "agents.N=100/protocol.kind=smith");
  EXPECT_EQ(points[1].folder, "agents.N=100/protocol.kind=bnn");
  EXPECT_EQ(points[5].folder, "agents.N=1000/protocol.kind=logit");
  ASSERT_EQ(points[4].overrides.size(), 2u);
  EXPECT_EQ(points[4].overrides[0].key, "agents.N");
  EXPECT_EQ(points[4].overrides[0].value, "1000");
  EXPECT_EQ(points[4].overrides[1].key, "protocol.kind");
  EXPECT_EQ(points[4].overrides[1].value, "\"bnn\"");
}

TEST(Sweep, NoAxesIsOnePointInTheFolderItself) {
  const auto points = expand_sweep({});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(points[0].overrides.empty());
  EXPECT_EQ(points[0].folder, "");
}

TEST(Sweep, FolderNamesAreSafe) {
  EXPECT_EQ(sweep_folder_name("initial.x", "[0.5, 0.3, 0.2]"), "initial.x=0.5_0.3_0.2");
  EXPECT_EQ(sweep_folder_name("name", "\"a/b\""), "name=a_b");
  EXPECT_EQ(sweep_folder_name("rate.lambda", "1e-3"), "rate.lambda=1e-3");
}

TEST(Sweep, CollisionsAndRepeatedKeysAreErrors) {
  EXPECT_THROW(expand_sweep({parse_sweep("name=\"a/b\",\"a:b\"")}), InputError);
  EXPECT_THROW(expand_sweep({parse_sweep("agents.N=1,2"), parse_sweep("agents.N=3")}), InputError);
}

}  // namespace
}  // namespace popsim
