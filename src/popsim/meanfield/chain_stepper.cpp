#include "popsim/meanfield/detail/chain_stepper.hpp"

#include <algorithm>
#include <cmath>

namespace popsim::meanfield_detail {

namespace {

// Terms below this share of the largest are dropped from a band.
constexpr double kBandCut = 1e-22;

// The Poisson terms T_j(x) = e^{-x} x^j / j!, j = 0, 1, ..., into t, far enough that the tail
// sums sum_{j >= n} T_j are exact to rounding for n < `needed`: on until past the mode x and
// below 1e-40 of the largest. x <= 1 in the solver (a handful of terms); any x > 0 works.
void poisson_terms(double x, int needed, std::vector<double>& t) {
  t.assign(1, std::exp(-x));
  double largest = t[0];
  for (int j = 1;; ++j) {
    t.push_back(t.back() * x / j);
    largest = std::max(largest, t.back());
    if (j >= needed && j > x && t.back() < 1e-40 * largest) break;
  }
}

// E at x for a chain of `stages`, into e: the terms T_j up to the band's width (the rest
// negligible), from the terms t at x.
void propagator(const std::vector<double>& t, double x, int stages, ChainPropagator& e) {
  const double largest = *std::max_element(t.begin(), t.end());
  std::size_t width = 0;
  while (width < static_cast<std::size_t>(stages) && width < t.size() &&
         (static_cast<double>(width) <= x || t[width] >= kBandCut * largest))
    ++width;
  e.band.assign(t.begin(),
                t.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(width, 1)));
}

}  // namespace

// Into `step`, reusing its storage (a step of a new length costs no allocation once the slots
// have grown: kinks and breakpoints make many).
void ChainStepper::compute(double h, ChainStep& step) {
  step.h = h;
  const double x = rate_ * h;
  poisson_terms(0.5 * x, 1, terms_);
  propagator(terms_, 0.5 * x, stages_, step.half);
  poisson_terms(x, 1, terms_);
  propagator(terms_, x, stages_, step.full);
  const auto width = static_cast<int>(step.full.band.size());
  // Tail sums S_n = sum_{j >= n} T_j(x) (the Poisson law's upper tail), summed from the far end
  // so that the small ones keep their digits.
  poisson_terms(x, width + 3, terms_);
  tail_.assign(terms_.size() + 1, 0.0);
  for (std::size_t j = terms_.size(); j-- > 0;) tail_[j] = tail_[j + 1] + terms_[j];
  // Moments M_p[m] = integral_0^h T_m(a u) (u / h)^p du
  //               = (m + 1) .. (m + p) S_{m + p + 1} / (a x^p).
  // In v = u / h (theta = 1 - v) the Lagrange basis on theta = 0, 1/2, 1 is
  // l_0 = 2 v^2 - v, l_1 = 4 v - 4 v^2, l_2 = 2 v^2 - 3 v + 1.
  step.w0.clear();
  step.w1.clear();
  step.w2.clear();
  for (int m = 0; m < width; ++m) {
    const auto mm = static_cast<std::size_t>(m);
    const double md = m;
    const double m0 = tail_[mm + 1] / rate_;
    const double m1 = (md + 1.0) * tail_[mm + 2] / (rate_ * x);
    const double m2 = (md + 1.0) * (md + 2.0) * tail_[mm + 3] / (rate_ * x * x);
    step.w0.push_back(2.0 * m2 - m1);
    step.w1.push_back(4.0 * (m1 - m2));
    step.w2.push_back(2.0 * m2 - 3.0 * m1 + m0);
  }
}

const ChainStep& ChainStepper::at(double h) {
  // Steps between grid times differ from the grid's step in the last bits of t (a relative
  // 1e-12 at t = 100): one within 1e-10 of a kept step reuses it. The stages then move as over
  // that step, off by that share of one step's change: below 1e-15 per step.
  for (ChainStep& kept : slots_)
    if (std::abs(kept.h - h) <= 1e-10 * h) return kept;
  // The longest step seen stays in slot 0 (the regular one, once it has come); the old one
  // moves to slot 1.
  const bool longest = h > slots_[0].h;
  if (longest) std::swap(slots_[0], slots_[1]);
  ChainStep& slot = slots_[longest ? 0 : 1];
  compute(h, slot);
  return slot;
}

double ChainStepper::advance(const ChainStep& step, const double* z, double phi0, double phi_half,
                             double phi1, double* out) const {
  const auto forced = static_cast<int>(step.w0.size());
  double before = 0.0, after = 0.0;
  for (int m = 0; m < stages_; ++m) {
    double v = step.full.stage(z, m);
    if (m < forced) {
      const auto mm = static_cast<std::size_t>(m);
      v += step.w0[mm] * phi0 + step.w1[mm] * phi_half + step.w2[mm] * phi1;
    }
    out[m] = v;
    before += z[m];
    after += v;
  }
  return before - after;
}

}  // namespace popsim::meanfield_detail
