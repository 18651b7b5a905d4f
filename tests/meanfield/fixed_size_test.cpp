// The mean field's fixed-size path (Kernel<..., 3>, which integrate_meanfield takes for a
// 3-strategy matrix game under Smith) does the dynamic path's arithmetic in the same order, so
// its outputs are the same bit for bit; and TransitPairs::balance, which sums each strategy's
// pairs in a register, gives the bytes of the loop over pairs that it replaced.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/meanfield/detail/kernel.hpp"
#include "popsim/meanfield/detail/switching.hpp"

namespace popsim {
namespace {

// Every sample's t, x, y_to and lambda, then the step counts, from Kernel<LinearGame, Smith,
// Size> on the problem.
template <int Size>
std::vector<double> solve_with_size(const Problem& problem, const MeanfieldOptions& options) {
  const Game game = flat_game(problem);
  const Protocol& protocol = problem.populations.front().protocol;
  const meanfield_detail::KernelSetup setup(switching_functions(protocol, game.size()),
                                            flat_delays(problem), problem.layout(), options);
  RateControl rates(problem);
  std::vector<double> out;
  auto record = [&out](const MeanfieldSample& s) {
    out.push_back(s.t);
    for (Index i = 0; i < s.x.size(); ++i) out.push_back(s.x[i]);
    for (Index i = 0; i < s.y_to.size(); ++i) out.push_back(s.y_to[i]);
    out.insert(out.end(), s.lambda.begin(), s.lambda.end());
  };
  meanfield_detail::Kernel<LinearGame, Smith, Size> kernel(
      std::get<LinearGame>(game.model()), std::get<Smith>(protocol.model()), setup,
      flat_initial_state(problem), rates, options, SampleSink(record));
  const MeanfieldStats stats = kernel.run();
  for (long count : {stats.steps, stats.rejected, stats.kinks})
    out.push_back(static_cast<double>(count));
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Fig. 1 (fixed rate) and fig. 3 (Algorithm 1: rate changes, their breakpoints and echoes).
TEST(MeanfieldFixedSize, SameBitsAsTheDynamicPath) {
  for (const Scenario& s : {testing::paper_fig1(100000), testing::paper_fig3()}) {
    const MeanfieldOptions options = meanfield_options(s, MeanfieldSpec{0.01});
    const std::vector<double> fixed = solve_with_size<3>(s, options);
    const std::vector<double> dynamic = solve_with_size<-1>(s, options);
    ASSERT_GT(fixed.size(), 300u * 8u) << s.name;  // 301 samples and the counts
    EXPECT_TRUE(same_bits(fixed, dynamic)) << s.name;
  }
}

// With an instant pair (d = 0) among delayed ones, from a start, and without.
TEST(TransitPairsBalance, SameBitsAsTheLoopOverPairs) {
  Delays delays = Delays::abs_diff(4, 0.7);
  delays.d(2, 1) = 0.0;
  delays.d(0, 3) = 0.0;
  const TransitPairs pairs(delays);
  ASSERT_LT(pairs.delayed(), pairs.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> start(4), departed(static_cast<std::size_t>(pairs.size())),
        arrived(static_cast<std::size_t>(pairs.delayed()));
    for (std::vector<double>* v : {&start, &departed, &arrived})
      for (double& x : *v) x = value(rng) * std::pow(10.0, 6.0 * value(rng));
    for (const bool from_start : {true, false}) {
      const double* from = from_start ? start.data() : nullptr;
      std::vector<double> loop(4, 0.0), summed(4);
      if (from != nullptr) loop = start;
      for (Index k = 0; k < pairs.size(); ++k) {
        const auto uk = static_cast<std::size_t>(k);
        loop[static_cast<std::size_t>(pairs[k].from)] -= departed[uk];
        loop[static_cast<std::size_t>(pairs[k].to)] +=
            k < pairs.delayed() ? arrived[uk] : departed[uk];
      }
      pairs.balance(from, departed.data(), arrived.data(), summed.data());
      EXPECT_TRUE(same_bits(loop, summed)) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace popsim
