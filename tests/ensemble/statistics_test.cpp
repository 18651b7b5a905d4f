// Statistics against values computed by hand. Tolerance 1e-12: the inputs are short decimals,
// so the only error is double rounding in a handful of operations.
#include "popsim/ensemble/statistics.hpp"

#include "popsim/core/random.hpp"
#include "popsim/io/ensemble_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace popsim {
namespace {

constexpr double kTol = 1e-12;

Vector vec(std::initializer_list<double> values) {
  Vector v(static_cast<Index>(values.size()));
  Index k = 0;
  for (double value : values) v[k++] = value;
  return v;
}

TEST(Statistics, SummaryOfFiveValuesByHand) {
  std::vector<double> values{4.0, 1.0, 10.0, 3.0, 2.0};
  const Summary s = summarize(values);
  EXPECT_NEAR(s.mean, 4.0, kTol);
  // sum of squared deviations 9 + 4 + 1 + 0 + 36 = 50, over R - 1 = 4.
  EXPECT_NEAR(s.sd, std::sqrt(12.5), kTol);
  // Type 7: h = 4 p; q05: h = 0.2 -> 1 + 0.2 (2 - 1); q95: h = 3.8 -> 4 + 0.8 (10 - 4).
  EXPECT_NEAR(s.q05, 1.2, kTol);
  EXPECT_NEAR(s.q50, 3.0, kTol);
  EXPECT_NEAR(s.q95, 8.8, kTol);
}

TEST(Statistics, OneReplicateHasAnUndefinedSdAndItsValueAsEveryQuantile) {
  std::vector<double> values{0.7};
  const Summary s = summarize(values);
  EXPECT_EQ(s.mean, 0.7);
  EXPECT_TRUE(std::isnan(s.sd)) << s.sd;  // written as an empty field
  EXPECT_EQ(s.q05, 0.7);
  EXPECT_EQ(s.q50, 0.7);
  EXPECT_EQ(s.q95, 0.7);
}

TEST(Statistics, QuantileEndpointsAndEvenCountMedian) {
  const std::vector<double> sorted{1.0, 2.0, 4.0, 8.0};
  EXPECT_EQ(quantile_sorted(sorted, 0.0), 1.0);
  EXPECT_EQ(quantile_sorted(sorted, 1.0), 8.0);
  EXPECT_NEAR(quantile_sorted(sorted, 0.5), 3.0, kTol);  // h = 1.5
}

TEST(Statistics, SelectionGivesExactlyTheSortedQuantiles) {
  Engine engine = stream(11, 0);
  for (std::size_t size : {1u, 2u, 3u, 20u, 21u, 1000u}) {
    std::vector<double> values(size);
    for (double& v : values) v = std::floor(10.0 * uniform01(engine));  // with ties
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const std::vector<double> p{0.0, 0.05, 0.5, 0.95, 1.0};
    const std::vector<double> q = quantiles_by_selection(values, p);
    for (std::size_t k = 0; k < p.size(); ++k)
      EXPECT_EQ(q[k], quantile_sorted(sorted, p[k])) << "size " << size << " p " << p[k];
  }
}

TEST(Statistics, AnyNaNMakesTheQuantityUndefined) {
  std::vector<double> values{1.0, std::nan(""), 3.0};
  const Summary s = summarize(values);
  EXPECT_TRUE(std::isnan(s.mean) && std::isnan(s.sd) && std::isnan(s.q05) && std::isnan(s.q50) &&
              std::isnan(s.q95));
}

// Three replicates of a 2-strategy path with 2 rows; row 1 differs between replicates.
ReplicateStore tiny_store() {
  ReplicateStore store(3);
  const double x1[3] = {0.4, 0.2, 0.3}, x2[3] = {0.5, 0.6, 0.3};
  const double y1[3] = {0.1, 0.1, 0.2}, y2[3] = {0.0, 0.1, 0.2};
  const double lambda[3] = {1.0, 2.0, 0.5};
  for (int r = 0; r < 3; ++r) {
    Trajectory path(2);
    path.append(0.0, vec({0.5, 0.5}), vec({0.0, 0.0}), 1.0);
    path.append(0.5, vec({x1[r], x2[r]}), vec({y1[r], y2[r]}), lambda[r]);
    store.put(r, path);
  }
  return store;
}

// F(x) = (0, x2).
Game second_pays() {
  Matrix A = Matrix::Zero(2, 2);
  A(1, 1) = 1.0;
  return Game::matrix(A, Vector::Zero(2));
}

TEST(Statistics, TinyEnsembleByHand) {
  // Smith with rho = 0.5: S = 1/2 x1 rho (x2 - 0)^2 = 0.25 x1 x2^2. The NE is (0, 1).
  const Game game = second_pays();
  const Protocol protocol{Smith{0.5}};
  const std::vector<Vector> equilibria{vec({0.0, 1.0})};
  const EnsembleStatistics stats =
      ensemble_statistics(tiny_store(), QuantityContext{game, protocol, equilibria}, 2);
  ASSERT_EQ(stats.quantities, (std::vector<std::string>{"x1", "x2", "y1", "y2", "y", "lambda",
                                                        "storage", "dist_ne"}));
  // Row 0: every replicate the same.
  EXPECT_NEAR(stats.at(0, 0).mean, 0.5, kTol);
  EXPECT_EQ(stats.at(0, 0).sd, 0.0);
  // Row 1, x1 in {0.4, 0.2, 0.3}: mean 0.3, sd 0.1, h = 2p: q05 0.2 + 0.1*0.1, q95 0.3 + 0.9*0.1.
  const Summary x1 = stats.at(1, 0);
  EXPECT_NEAR(x1.mean, 0.3, kTol);
  EXPECT_NEAR(x1.sd, 0.1, kTol);
  EXPECT_NEAR(x1.q05, 0.21, kTol);
  EXPECT_NEAR(x1.q50, 0.3, kTol);
  EXPECT_NEAR(x1.q95, 0.39, kTol);
  // y = y1 + y2 in {0.1, 0.2, 0.4}: mean 0.7/3, squared deviations sum 0.14/3, over 2.
  const Summary y = stats.at(1, 4);
  EXPECT_NEAR(y.mean, 0.7 / 3.0, kTol);
  EXPECT_NEAR(y.sd, std::sqrt(0.07 / 3.0), kTol);
  EXPECT_NEAR(y.q05, 0.11, kTol);
  EXPECT_NEAR(y.q95, 0.38, kTol);
  // lambda in {1, 2, 0.5}: sorted 0.5, 1, 2.
  const Summary lambda = stats.at(1, 5);
  EXPECT_NEAR(lambda.mean, 3.5 / 3.0, kTol);
  EXPECT_NEAR(lambda.q05, 0.55, kTol);
  EXPECT_NEAR(lambda.q50, 1.0, kTol);
  EXPECT_NEAR(lambda.q95, 1.9, kTol);
  // storage in {0.025, 0.018, 0.00675}; dist_ne in {sqrt .41, sqrt .2, sqrt .58}.
  EXPECT_NEAR(stats.at(1, 6).mean, (0.025 + 0.018 + 0.00675) / 3.0, kTol);
  EXPECT_NEAR(stats.at(1, 6).q50, 0.018, kTol);
  EXPECT_NEAR(stats.at(1, 7).q50, std::sqrt(0.41), kTol);
}

TEST(Statistics, UndefinedQuantitiesAreEmptyInTheCsv) {
  // No equilibria are given: dist_ne stays empty. Logit's storage column is S-bar with rho = 1,
  // the quantity step-down watches: 1/2 x1 x2^2, twice the values of rho = 0.5 above.
  const Game game = second_pays();
  const Protocol protocol{Logit{0.1}};
  const std::vector<Vector> none;
  const EnsembleStatistics stats =
      ensemble_statistics(tiny_store(), QuantityContext{game, protocol, none}, 1);
  const std::string csv = ensemble_csv(stats);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,quantity,mean,sd,q05,q50,q95");
  EXPECT_NEAR(stats.at(1, 6).q50, 0.036, kTol);
  EXPECT_NEAR(stats.at(1, 6).mean, (0.05 + 0.036 + 0.0135) / 3.0, kTol);
  EXPECT_NE(csv.find("\n0.5,dist_ne,,,,,\n"), std::string::npos);
  EXPECT_NE(csv.find("\n0,x1,0.5,0,0.5,0.5,0.5\n"), std::string::npos);
  // 2 rows x 8 quantities + header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 17);
}

}  // namespace
}  // namespace popsim
