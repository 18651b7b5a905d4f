// The transit-time laws: their means are the delay matrix's, their distribution functions and
// quantiles invert each other, and Boost.Random's draws follow them (one-sample KS).
#include "popsim/model/transit_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "popsim/core/random.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {
namespace {

std::vector<TransitLaw> every_parametric_law() {
  return {TransitLaw::exponential(), TransitLaw::erlang(4),    TransitLaw::gamma(0.5),
          TransitLaw::gamma(2.5),    TransitLaw::uniform(0.5), TransitLaw::lognormal(0.5),
          TransitLaw::lognormal(1.5)};
}

// sup_t |F_n(t) - F(t)| of the draws against the law's distribution function.
double ks_distance(std::vector<double> draws, const TransitLaw& law, double mean) {
  std::sort(draws.begin(), draws.end());
  const auto n = static_cast<double>(draws.size());
  double d = 0.0;
  for (std::size_t k = 0; k < draws.size(); ++k) {
    const double f = law.cdf(mean, draws[k]);
    d = std::max({d, std::abs(f - static_cast<double>(k) / n),
                  std::abs(static_cast<double>(k + 1) / n - f)});
  }
  return d;
}

TEST(TransitLaw, DrawsFollowTheLawAndItsMean) {
  // 20000 draws, seed fixed: the KS bound 1.95 / sqrt(n) is the 0.1% level of the Kolmogorov
  // distribution; the mean within 4.5 standard errors (cv * mean / sqrt(n)).
  constexpr int kDraws = 20000;
  const double mean = 2.0;
  for (const TransitLaw& law : every_parametric_law()) {
    Engine rng = stream(7, 0);
    std::vector<double> draws;
    double sum = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      draws.push_back(law.sample(mean, rng));
      sum += draws.back();
      ASSERT_GE(draws.back(), 0.0) << law.describe();
    }
    const double standard_error = law.coefficient_of_variation() * mean / std::sqrt(kDraws);
    EXPECT_NEAR(sum / kDraws, mean, 4.5 * standard_error) << law.describe();
    EXPECT_LT(ks_distance(draws, law, mean), 1.95 / std::sqrt(kDraws)) << law.describe();
  }
}

TEST(TransitLaw, QuantileInvertsTheDistributionFunction) {
  for (const TransitLaw& law : every_parametric_law())
    for (double p : {0.01, 0.25, 0.5, 0.9, 0.999}) {
      const double t = law.quantile(1.5, p);
      EXPECT_NEAR(law.cdf(1.5, t), p, 1e-9) << law.describe() << " p = " << p;
    }
  EXPECT_TRUE(std::isinf(TransitLaw::erlang(3).quantile(1.0, 1.0)));
  EXPECT_DOUBLE_EQ(TransitLaw::uniform(0.5).quantile(2.0, 1.0), 3.0);
}

TEST(TransitLaw, CoefficientsOfVariation) {
  EXPECT_DOUBLE_EQ(TransitLaw::fixed().coefficient_of_variation(), 0.0);
  EXPECT_DOUBLE_EQ(TransitLaw::exponential().coefficient_of_variation(), 1.0);
  EXPECT_DOUBLE_EQ(TransitLaw::erlang(4).coefficient_of_variation(), 0.5);
  EXPECT_DOUBLE_EQ(TransitLaw::uniform(std::sqrt(3.0) * 0.2).coefficient_of_variation(), 0.2);
  EXPECT_DOUBLE_EQ(TransitLaw::lognormal(0.7).coefficient_of_variation(), 0.7);
}

TEST(TransitLaw, FixedIsTheMeanItself) {
  Engine rng = stream(1, 0);
  const TransitLaw fixed = TransitLaw::fixed();
  EXPECT_EQ(fixed.sample(1.25, rng), 1.25);
  EXPECT_EQ(fixed.cdf(1.25, 1.2499), 0.0);
  EXPECT_EQ(fixed.cdf(1.25, 1.25), 1.0);
  // A fixed law draws nothing: the stream is untouched.
  Engine untouched = stream(1, 0);
  EXPECT_EQ(rng(), untouched());
}

TEST(EmpiricalShape, SamplesAreRescaledToMeanOne) {
  const EmpiricalShape shape = EmpiricalShape::from_samples({3.0, 1.0, 2.0}, "t.csv");
  EXPECT_EQ(shape.points, (std::vector<double>{0.5, 1.0, 1.5}));
  const TransitLaw law = TransitLaw::of_shape(std::make_shared<EmpiricalShape>(shape));
  EXPECT_DOUBLE_EQ(law.cdf(4.0, 2.0), 1.0 / 3.0);  // mean 4: points 2, 4, 6
  EXPECT_DOUBLE_EQ(law.quantile(4.0, 0.5), 4.0);
  EXPECT_NEAR(law.coefficient_of_variation(), std::sqrt(1.0 / 6.0), 1e-12);
  Engine rng = stream(3, 0);
  double sum = 0.0;
  for (int k = 0; k < 30000; ++k) sum += law.sample(4.0, rng);
  EXPECT_NEAR(sum / 30000, 4.0, 4.5 * 4.0 * std::sqrt(1.0 / 6.0) / std::sqrt(30000.0));
}

TEST(EmpiricalShape, HistogramIsUniformWithinBins) {
  // Bins [0, 1] and [1, 3] with weights 1 and 3: mean (0.5 + 3 * 2) / 4 = 1.625.
  const EmpiricalShape shape = EmpiricalShape::from_histogram({0, 1, 3}, {1, 3}, "h.csv");
  const TransitLaw law = TransitLaw::of_shape(std::make_shared<EmpiricalShape>(shape));
  EXPECT_NEAR(law.cdf(1.625, 1.0), 0.25, 1e-12);
  EXPECT_NEAR(law.cdf(1.625, 2.0), 0.25 + 0.75 * 0.5, 1e-12);
  EXPECT_NEAR(law.quantile(1.625, 0.625), 2.0, 1e-12);
  Engine rng = stream(5, 0);
  std::vector<double> draws;
  for (int k = 0; k < 20000; ++k) draws.push_back(law.sample(1.625, rng));
  EXPECT_LT(ks_distance(draws, law, 1.625), 1.95 / std::sqrt(20000.0));
}

TEST(EmpiricalShape, RefusesWhatIsNoLaw) {
  EXPECT_THROW(EmpiricalShape::from_samples({}, "t.csv"), std::invalid_argument);
  EXPECT_THROW(EmpiricalShape::from_samples({1.0, -0.5}, "t.csv"), std::invalid_argument);
  EXPECT_THROW(EmpiricalShape::from_samples({0.0, 0.0}, "t.csv"), std::invalid_argument);
  EXPECT_THROW(EmpiricalShape::from_histogram({0, 1}, {0}, "h.csv"), std::invalid_argument);
  EXPECT_THROW(EmpiricalShape::from_histogram({1, 1}, {1}, "h.csv"), std::invalid_argument);
}

TEST(TransitLaw, ChecksNameTheKey) {
  const auto first_key = [](const TransitLaw& law) {
    Violations out;
    check_transit_law(law, "delays.", out);
    return out.empty() ? std::string() : out.front().key;
  };
  EXPECT_EQ(first_key(TransitLaw::erlang(4)), "");
  EXPECT_EQ(first_key(TransitLaw::erlang(0)), "delays.shape");
  TransitLaw fractional = TransitLaw::erlang(2);
  fractional.shape = 2.5;
  EXPECT_EQ(first_key(fractional), "delays.shape");
  EXPECT_EQ(first_key(TransitLaw::gamma(-1.0)), "delays.shape");
  EXPECT_EQ(first_key(TransitLaw::gamma(std::nan(""))), "delays.shape");
  EXPECT_EQ(first_key(TransitLaw::uniform(0.0)), "delays.spread");
  EXPECT_EQ(first_key(TransitLaw::uniform(1.5)), "delays.spread");
  EXPECT_EQ(first_key(TransitLaw::lognormal(-0.1)), "delays.cv");
  EXPECT_EQ(first_key(TransitLaw::lognormal(INFINITY)), "delays.cv");
}

TEST(Delays, LawsPerPairAndForbiddenMoves) {
  Delays delays = Delays::abs_diff(3, 1.0);
  EXPECT_TRUE(delays.all_fixed());
  delays.pair_laws.push_back({0, 2, TransitLaw::erlang(3)});
  EXPECT_FALSE(delays.all_fixed());
  EXPECT_EQ(delays.law_of(0, 2).stages(), 3);
  EXPECT_TRUE(delays.law_of(2, 0).is_fixed());
  delays.forbid(0, 2);
  EXPECT_FALSE(delays.allowed(0, 2));
  EXPECT_TRUE(delays.allowed(2, 0));
  // The forbidden pair carried the only random law, and the longest delay.
  EXPECT_TRUE(delays.all_fixed());
  EXPECT_DOUBLE_EQ(delays.max(), 2.0);  // 2 -> 0 is still allowed
  delays.forbid(2, 0);
  EXPECT_DOUBLE_EQ(delays.max(), 1.0);
  EXPECT_DOUBLE_EQ(delays.into_totals()[2], 1.0);  // only 1 -> 2 remains into 2
}

}  // namespace
}  // namespace popsim
