// The chains' exact step (meanfield/detail/chain_stepper.hpp) against the chain's ODE solved by
// brute force: classical Runge-Kutta with up to 2^14 substeps of the step (its error,
// (a h / 2^14)^4, is below rounding; its own rounding stays below 1e-14), for a departure flux
// that is the quadratic through the three values the step is given. The exact step must then agree
// to rounding, for a short and a long chain, a full step (a h = 1, the longest the solver takes)
// and a tiny one (a kink's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "popsim/meanfield/detail/chain_stepper.hpp"

namespace popsim::meanfield_detail {
namespace {

// The chain z_1' = phi(t) - a z_1, z_m' = a (z_{m-1} - z_m) over [0, h], phi the quadratic with
// phi(0) = p0, phi(h/2) = ph, phi(h) = p1.
std::vector<double> brute_force(double a, double h, std::vector<double> z, double p0, double ph,
                                double p1) {
  const auto phi = [&](double t) {
    const double th = t / h;  // Lagrange on 0, 1/2, 1
    return p0 * 2.0 * (th - 0.5) * (th - 1.0) - ph * 4.0 * th * (th - 1.0) +
           p1 * 2.0 * th * (th - 0.5);
  };
  const std::size_t k = z.size();
  const auto slope = [&](double t, const std::vector<double>& s) {
    std::vector<double> ds(k);
    ds[0] = phi(t) - a * s[0];
    for (std::size_t m = 1; m < k; ++m) ds[m] = a * (s[m - 1] - s[m]);
    return ds;
  };
  const auto plus = [&](const std::vector<double>& s, double c, const std::vector<double>& d) {
    std::vector<double> out(k);
    for (std::size_t m = 0; m < k; ++m) out[m] = s[m] + c * d[m];
    return out;
  };
  // 2^14 substeps per unit of a h (at least 64): fewer for a tiny step, whose rounding would
  // otherwise add up over many substeps that each change z by almost nothing.
  const int substeps = std::max(64, static_cast<int>(std::ceil(a * h * (1 << 14))));
  const double dt = h / substeps;
  for (int n = 0; n < substeps; ++n) {
    const double t = n * dt;
    const auto k1 = slope(t, z), k2 = slope(t + dt / 2, plus(z, dt / 2, k1));
    const auto k3 = slope(t + dt / 2, plus(z, dt / 2, k2)), k4 = slope(t + dt, plus(z, dt, k3));
    for (std::size_t m = 0; m < k; ++m) z[m] += dt / 6 * (k1[m] + 2 * (k2[m] + k3[m]) + k4[m]);
  }
  return z;
}

TEST(ChainStepper, StepIsTheExactSolutionForAQuadraticFlux) {
  for (const int stages : {1, 4, 12}) {
    const double mean = 2.0, rate = stages / mean;
    for (const double h : {1.0 / rate, 0.01, 3e-7}) {
      ChainStepper stepper(rate, stages);
      std::vector<double> z(static_cast<std::size_t>(stages));
      for (int m = 0; m < stages; ++m) z[static_cast<std::size_t>(m)] = 0.01 * (1 + m % 3);
      const double p0 = 0.05, ph = 0.08, p1 = 0.02;
      std::vector<double> out(z.size());
      const double drop = stepper.advance(stepper.at(h), z.data(), p0, ph, p1, out.data());
      const std::vector<double> expected = brute_force(rate, h, z, p0, ph, p1);
      double before = 0.0, after = 0.0;
      for (std::size_t m = 0; m < z.size(); ++m) {
        EXPECT_NEAR(out[m], expected[m], 1e-14) << stages << " stages, h = " << h << ", m = " << m;
        before += z[m];
        after += out[m];
      }
      EXPECT_DOUBLE_EQ(drop, before - after);
    }
  }
}

TEST(ChainStepper, KeepsTheRegularStepAndTheLastOther) {
  ChainStepper stepper(4.0, 4);
  const ChainStep* regular = &stepper.at(0.01);
  EXPECT_EQ(stepper.at(0.01 * (1.0 + 1e-12)).h, 0.01);  // grid rounding: the same step
  EXPECT_EQ(stepper.at(0.003).h, 0.003);
  EXPECT_EQ(&stepper.at(0.01), regular);  // still kept
  EXPECT_EQ(stepper.at(0.004).h, 0.004);  // replaces 0.003
  EXPECT_EQ(stepper.at(0.01).h, 0.01);
  // With phi = 0 over a step the propagator is the Poisson law of stages passed.
  const ChainStep& step = stepper.at(0.01);
  const double x = 4.0 * 0.01;
  for (int j = 0; j < 4; ++j)
    EXPECT_NEAR(step.full.from_first(j), std::exp(-x) * std::pow(x, j) / std::tgamma(j + 1.0),
                1e-18);
}

}  // namespace
}  // namespace popsim::meanfield_detail
