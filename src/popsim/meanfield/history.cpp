#include <algorithm>

#include "popsim/meanfield/detail/history.hpp"

namespace popsim {
namespace {

// Quartic r(theta) = c0 + c1 theta + ... + c4 theta^4 through f(0), f(1/3), f(2/3), f(1) with
// integral over [0, 1] equal to `mean`. The cubic through the four values comes from Newton's
// forward differences in s = 3 theta; w(theta) = theta (theta - 1/3)(theta - 2/3)(theta - 1)
// vanishes at the four nodes and has integral -1/270, so adding beta * w fixes the integral.
// For a smooth flux the correction is of the size of the interpolation error, O(h^4).
void fit_profile(double f0, double fa, double fb, double f1, double mean, double* c) {
  const double d1 = fa - f0;
  const double d2 = fb - 2.0 * fa + f0;
  const double d3 = f1 - 3.0 * fb + 3.0 * fa - f0;
  const double a1 = 3.0 * d1 - 1.5 * d2 + d3;
  const double a2 = 4.5 * d2 - 4.5 * d3;
  const double a3 = 4.5 * d3;
  const double cubic_mean = (f0 + 3.0 * fa + 3.0 * fb + f1) / 8.0;
  const double beta = -270.0 * (mean - cubic_mean);
  c[0] = f0;
  c[1] = a1 - (2.0 / 9.0) * beta;
  c[2] = a2 + (11.0 / 9.0) * beta;
  c[3] = a3 - 2.0 * beta;
  c[4] = beta;
}

}  // namespace

FluxHistory::FluxHistory(const TransitPairs& pairs, double snap_tolerance)
    : pairs_(pairs),
      tolerance_(snap_tolerance),
      stride_(static_cast<std::size_t>(pairs.in_history() * kStride)) {}

void FluxHistory::grow() {
  const std::size_t old_capacity = begin_.size();
  const std::size_t capacity = std::max<std::size_t>(64, 2 * old_capacity);
  std::vector<Time> begin(capacity), end(capacity);
  std::vector<double> profiles(capacity * stride_);
  const std::size_t new_mask = capacity - 1;
  for (Index q = base_; q < count_; ++q) {
    const std::size_t from = slot(q), to = static_cast<std::size_t>(q) & new_mask;
    begin[to] = begin_[from];
    end[to] = end_[from];
    std::copy_n(profiles_.begin() + static_cast<std::ptrdiff_t>(from * stride_), stride_,
                profiles.begin() + static_cast<std::ptrdiff_t>(to * stride_));
  }
  begin_.swap(begin);
  end_.swap(end);
  profiles_.swap(profiles);
  mask_ = new_mask;
}

void FluxHistory::append(Time t0, Time t1, const StepFluxes& f) {
  if (static_cast<std::size_t>(count_ - base_) == begin_.size()) grow();
  const std::size_t at = slot(count_++);
  begin_[at] = t0;
  end_[at] = t1;
  const double h = t1 - t0;
  double* out = profiles_.data() + at * stride_;
  for (Index k = 0; k < pairs_.in_history(); ++k, out += kStride) {
    fit_profile(f.rate[k] * f.start[k], f.rate[k] * f.third[k], f.rate[k] * f.two_thirds[k],
                f.rate[k] * f.end[k], f.mass[k] / h, out);
    out[5] = f.mass[k];
  }
}

void FluxHistory::forget_before(Index step) {
  base_ = std::clamp(step, base_, count_);
}

void FluxHistory::export_since(Time now, double span, TransitHistory& out) const {
  const Index n = pairs_.strategies();
  out = TransitHistory{};
  Index first = base_;
  while (first < count_ && end(first) <= now - span) ++first;
  for (Index q = first; q < count_; ++q) {
    if (q == first) out.edges.push_back(begin(q) - now);
    out.edges.push_back(end(q) - now);
    for (std::vector<Matrix>* m : {&out.start, &out.third, &out.two_thirds, &out.end, &out.mass})
      m->push_back(Matrix::Zero(n, n));
    for (Index k = 0; k < pairs_.delayed(); ++k) {
      const double* c = profile(q, k);
      const auto at = [c](double t) {
        return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
      };
      const Index j = pairs_[k].from, i = pairs_[k].to;
      out.start.back()(j, i) = at(0.0);
      out.third.back()(j, i) = at(1.0 / 3.0);
      out.two_thirds.back()(j, i) = at(2.0 / 3.0);
      out.end.back()(j, i) = at(1.0);
      out.mass.back()(j, i) = c[5];
    }
  }
  if (!out.edges.empty()) out.edges.back() = 0.0;  // the observation's time itself
}

void FluxHistory::append_before_start(const TransitHistory& before) {
  const Index delayed = pairs_.delayed();
  std::vector<double> f0(static_cast<std::size_t>(delayed)), fa(f0), fb(f0), f1(f0), mass(f0),
      rate(f0.size(), 1.0);
  for (Index b = 0; b < before.intervals(); ++b) {
    const auto ub = static_cast<std::size_t>(b);
    for (Index k = 0; k < delayed; ++k) {
      const Index j = pairs_[k].from, i = pairs_[k].to;
      const auto uk = static_cast<std::size_t>(k);
      f0[uk] = before.start[ub](j, i);
      fa[uk] = before.third[ub](j, i);
      fb[uk] = before.two_thirds[ub](j, i);
      f1[uk] = before.end[ub](j, i);
      mass[uk] = before.mass[ub](j, i);
    }
    append(before.edges[ub], before.edges[ub + 1],
           StepFluxes{f0.data(), fa.data(), fb.data(), f1.data(), mass.data(), rate.data()});
  }
}

}  // namespace popsim
