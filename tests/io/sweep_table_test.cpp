#include "popsim/io/sweep_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace popsim {
namespace {

// Statistics with one quantity "q" whose final mean and sd are given.
EnsembleStatistics final_only(double mean, double sd, int replicates) {
  EnsembleStatistics s;
  s.times = {0.0, 1.0};
  s.quantities = {"q"};
  s.replicates = replicates;
  s.cells = {Summary{9, 9, 9, 9, 9}, Summary{mean, sd, 0, 0, 0}};
  return s;
}

TEST(SweepTable, OneLinePerPointWithFinalMeanAndSd) {
  const std::vector<SweepAxis> axes{parse_sweep("agents.N=10,20"),
                                    parse_sweep("initial.x=[0.5,0.5]")};
  const auto points = expand_sweep(axes);
  const std::string csv =
      sweep_csv(axes, points, {final_only(0.25, 0.5, 4), final_only(0.75, std::nan(""), 4)});
  EXPECT_EQ(csv,
            "agents.N,initial.x,folder,replicates,q_final_mean,q_final_sd\n"
            "10,\"[0.5,0.5]\",agents.N=10/initial.x=0.5_0.5,4,0.25,0.5\n"
            "20,\"[0.5,0.5]\",agents.N=20/initial.x=0.5_0.5,4,0.75,\n");
}

TEST(SweepTable, CsvFieldQuoting) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("\"smith\""), "\"\"\"smith\"\"\"");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
}

}  // namespace
}  // namespace popsim
