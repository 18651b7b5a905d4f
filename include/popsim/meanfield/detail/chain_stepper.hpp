// The exact propagator of one transit chain over a step (the linear chain trick: k stages of
// rate a = k / d, z_1' = phi - a z_1, z_m' = a (z_{m-1} - z_m)). The chain is linear with
// constant coefficients, so over a time tau its free evolution is z(tau) = E(tau) z(0) with
// E lower-triangular Toeplitz, E_{m,l} = T_{m-l}(a tau), T_j(x) = e^{-x} x^j / j! (a Poisson
// law: the number of stages passed). The departures phi enter stage 1; with phi over the step
// [0, h] the quadratic through its values at theta = 0, 1/2, 1 (the Runge-Kutta step's own
// departure quadrature: it integrates to the departed mass), the forced part is
//   integral_0^h E(h - s) e_1 phi(s) ds = w_0 phi(0) + w_1 phi(h/2) + w_2 phi(h),
// w_n[m] = integral_0^h T_m(a u) l_n(1 - u/h) du (l_n the quadratic's Lagrange basis), which
// are Poisson tail sums in closed form (moments(), chain_stepper.cpp). So the stages carry no
// time-stepping error of their own: what is left is the interpolation of phi, as for the fixed
// delays' history. The terms T_j decay faster than geometrically (a h <= 1: the solver's step
// is at most d / k), so E and w are kept as bands of the first width() stages, the rest below
// 1e-22 of the largest (the solver moves the mass by balance, so the cut costs no mass).
#pragma once

#include <vector>

namespace popsim::meanfield_detail {

// E(tau) as its band T_0 .. T_{width - 1} (at most the chain's stages).
struct ChainPropagator {
  std::vector<double> band;

  // (E z)_m for the stage m of z (z: the chain's `stages` values).
  double stage(const double* z, int m) const {
    double sum = 0.0;
    const int lowest = m - static_cast<int>(band.size()) + 1;
    for (int l = lowest > 0 ? lowest : 0; l <= m; ++l)
      sum += band[static_cast<std::size_t>(m - l)] * z[l];
    return sum;
  }
  // The coefficient E_{m,0}: how much of stage 1 reaches stage m + 1 (0 beyond the band).
  double from_first(int m) const {
    return m < static_cast<int>(band.size()) ? band[static_cast<std::size_t>(m)] : 0.0;
  }
};

// Everything one step of length h needs.
struct ChainStep {
  double h = -1.0;
  ChainPropagator half, full;  // E(h/2), E(h)
  // The forcing weights of phi at theta = 0, 1/2, 1, per stage (bands).
  std::vector<double> w0, w1, w2;
};

class ChainStepper {
 public:
  ChainStepper(double rate, int stages) : rate_(rate), stages_(stages) {}

  // The step of length h (computed on first use; the solver's full step and its last shorter
  // one are kept).
  const ChainStep& at(double h);

  // out = E(h) z + w_0 phi0 + w_1 phi_half + w_2 phi1, for the chain's stages; returns
  // sum(z) - sum(out).
  double advance(const ChainStep& step, const double* z, double phi0, double phi_half, double phi1,
                 double* out) const;

  int stages() const { return stages_; }
  double rate() const { return rate_; }

 private:
  void compute(double h, ChainStep& step);

  double rate_;
  int stages_;
  ChainStep slots_[2];  // [0]: the longest step seen (the regular one), [1]: the last other
  std::vector<double> terms_, tail_;  // scratch of compute()
};

}  // namespace popsim::meanfield_detail
