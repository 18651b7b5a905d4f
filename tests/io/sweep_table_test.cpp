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

// Metrics whose numbers say which column they belong to: transit_average 1.x, t_reach 2.x,
// tail_amplitude 3.x, final_lambda 4.x, with x = 1 (mean), 2 (sd), 3 (ci95).
PointMetrics numbered_metrics(int reached) {
  PointMetrics m;
  m.paths = 4;
  m.reached = reached;
  m.transit_average = {1.1, 1.2, 1.3};
  m.t_reach = {2.1, 2.2, 2.3};
  m.tail_amplitude = {3.1, 3.2, std::nan("")};
  m.final_lambda = {4.1, 4.2, 4.3};
  return m;
}

TEST(SweepTable, OneLinePerPointWithFinalsAndMetrics) {
  const std::vector<SweepAxis> axes{parse_sweep("agents.N=10,20"),
                                    parse_sweep("initial.x=[0.5,0.5]")};
  const auto points = expand_sweep(axes);
  const std::string csv =
      sweep_csv(axes, points, {final_only(0.25, 0.5, 4), final_only(0.75, std::nan(""), 4)},
                {numbered_metrics(4), numbered_metrics(1)});
  EXPECT_EQ(csv,
            "agents.N,initial.x,folder,replicates,q_final_mean,q_final_sd,reached,"
            "transit_average_mean,transit_average_sd,transit_average_ci95,t_reach_mean,"
            "t_reach_sd,t_reach_ci95,tail_amplitude_mean,tail_amplitude_sd,tail_amplitude_ci95,"
            "final_lambda_mean,final_lambda_sd,final_lambda_ci95\n"
            "10,\"[0.5,0.5]\",agents.N=10/initial.x=0.5_0.5,4,0.25,0.5,4,"
            "1.1,1.2,1.3,2.1,2.2,2.3,3.1,3.2,,4.1,4.2,4.3\n"
            "20,\"[0.5,0.5]\",agents.N=20/initial.x=0.5_0.5,4,0.75,,1,"
            "1.1,1.2,1.3,2.1,2.2,2.3,3.1,3.2,,4.1,4.2,4.3\n");
}

TEST(SweepTable, MeanFieldOneValuePerMetric) {
  const std::vector<SweepAxis> axes{parse_sweep("rate.lambda=0.5,1")};
  const auto points = expand_sweep(axes);
  OnePathMetrics reached{true, 0.1, 2.5, 0.01, 0.5};
  OnePathMetrics not_reached{false, 0.2, 30, std::nan(""), 1};
  // The second point has one more quantity: the columns are the union, empty where missing.
  const std::string csv = meanfield_sweep_csv(
      axes, points, {{{"x1"}, {0.25}}, {{"x1", "dist_ne"}, {0.75, std::nan("")}}},
      {reached, not_reached});
  EXPECT_EQ(csv,
            "rate.lambda,folder,x1_final,dist_ne_final,reached,transit_average,t_reach,"
            "tail_amplitude,final_lambda\n"
            "0.5,rate.lambda=0.5,0.25,,true,0.1,2.5,0.01,0.5\n"
            "1,rate.lambda=1,0.75,,false,0.2,30,,1\n");
}

TEST(SweepTable, CsvFieldQuoting) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("\"smith\""), "\"\"\"smith\"\"\"");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
}

}  // namespace
}  // namespace popsim
