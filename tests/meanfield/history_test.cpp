#include "popsim/meanfield/detail/history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace popsim {
namespace {

// Two strategies, both switches delayed by 1: two delayed pairs in one group.
struct TwoPairs {
  Delays delays = Delays::uniform(2, 1.0);
  TransitPairs pairs{delays};
};

void append_flux(FluxHistory& history, Time t0, Time t1, double (*f)(double), double mass) {
  const double h = t1 - t0;
  const double start[2] = {f(t0), f(t0)}, third[2] = {f(t0 + h / 3), f(t0 + h / 3)},
               two_thirds[2] = {f(t0 + 2 * h / 3), f(t0 + 2 * h / 3)}, end[2] = {f(t1), f(t1)},
               masses[2] = {mass, mass}, rate[2] = {1.0, 1.0};
  history.append(t0, t1, StepFluxes{start, third, two_thirds, end, masses, rate});
}

double cubic(double s) {
  return 0.3 + s * (0.2 - s * (0.5 - 0.7 * s));
}
double cubic_integral(double a, double b) {
  auto F = [](double s) { return s * (0.3 + s * (0.1 - s * (0.5 / 3 - 0.7 / 4 * s))); };
  return F(b) - F(a);
}

TEST(FluxHistory, ProfileOfACubicFluxIsExact) {
  TwoPairs setup;
  FluxHistory history(setup.pairs, 1e-12);
  append_flux(history, 0.5, 0.75, cubic, cubic_integral(0.5, 0.75));
  double rates[2];
  for (double theta : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    history.rates(0, HistoryPoint{0, theta}, rates);
    EXPECT_NEAR(rates[0], cubic(0.5 + 0.25 * theta), 1e-15);
  }
  double part[2], rest[2];
  history.delivered(0, HistoryPoint{0, 0.0}, HistoryPoint{0, 0.4}, part);
  history.delivered(0, HistoryPoint{0, 0.4}, HistoryPoint{0, 1.0}, rest);
  EXPECT_NEAR(part[0], cubic_integral(0.5, 0.6), 1e-16);
  EXPECT_NEAR(rest[0], cubic_integral(0.6, 0.75), 1e-16);
}

// The delivered pieces of a step add up to the departed mass, even when the profile's node
// values do not integrate to it (the quartic correction takes up the difference).
TEST(FluxHistory, PiecesAddUpToTheDepartedMass) {
  TwoPairs setup;
  FluxHistory history(setup.pairs, 1e-12);
  const double mass = 0.123456789e-3;
  append_flux(
      history, 0.0, 0.01, [](double s) { return 0.01 + std::sin(40 * s); }, mass);
  double total = 0.0, piece[2];
  HistoryPoint from{0, 0.0};
  for (double theta : {0.13, 0.5, 0.77, 1.0}) {
    history.delivered(0, from, HistoryPoint{0, theta}, piece);
    total += piece[0];
    from = {0, theta};
  }
  EXPECT_NEAR(total, mass, 8 * 2.2e-16 * mass);  // a few roundings of numbers below the mass
  history.delivered(0, HistoryPoint{0, 0.0}, HistoryPoint{0, 1.0}, piece);
  EXPECT_EQ(piece[0], mass);  // a whole step delivers exactly its mass
}

// At a boundary the end stage reads the left limit and the start stage the right limit, also
// when the position carries rounding of either sign; before t = 0 nothing departed.
TEST(FluxHistory, BoundariesUseOneSidedLimits) {
  TwoPairs setup;
  FluxHistory history(setup.pairs, 1e-12);
  append_flux(
      history, 0.0, 1.0, [](double) { return 1.0; }, 1.0);
  append_flux(
      history, 1.0, 2.0, [](double) { return 3.0; }, 3.0);  // the flux jumps at s = 1
  for (double u : {1.0 - 1e-15, 1.0, 1.0 + 1e-15}) {
    double rate[2];
    history.rates(0, history.locate(u, Side::left, {}), rate);
    EXPECT_DOUBLE_EQ(rate[0], 1.0) << u;
    history.rates(0, history.locate(u, Side::right, {}), rate);
    EXPECT_DOUBLE_EQ(rate[0], 3.0) << u;
  }
  EXPECT_EQ(history.locate(-1e-15, Side::left, {}).step, -1);
  EXPECT_EQ(history.locate(-0.5, Side::right, {}).step, -1);
  const HistoryPoint start = history.locate(-1e-15, Side::right, {});
  EXPECT_EQ(start.step, 0);
  EXPECT_EQ(start.theta, 0.0);
}

// Steps are kept in a ring buffer; forgetting old steps and growing keeps the recent ones.
TEST(FluxHistory, RingBufferKeepsTheStepsStillRead) {
  TwoPairs setup;
  FluxHistory history(setup.pairs, 1e-12);
  auto flux_of_step = [](Index q) { return 1.0 + static_cast<double>(q); };
  for (Index q = 0; q < 300; ++q) {
    if (q % 50 == 0) history.forget_before(q - 20);
    const double f = flux_of_step(q);
    const double v[2] = {f, f}, one[2] = {1.0, 1.0};
    history.append(static_cast<double>(q), static_cast<double>(q + 1), {v, v, v, v, v, one});
  }
  for (Index q = 250; q < 300; ++q) {
    double rate[2];
    const HistoryPoint at = history.locate(static_cast<double>(q) + 0.5, Side::right, {q - 1, 0});
    EXPECT_EQ(at.step, q);
    history.rates(0, at, rate);
    EXPECT_DOUBLE_EQ(rate[1], flux_of_step(q));
  }
}

}  // namespace
}  // namespace popsim
