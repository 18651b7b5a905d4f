// The history of departure fluxes that the delayed arrivals read from.
//
// Every accepted step [t0, t1] stores, for each delayed pair, the mass D that left during the
// step (the Runge-Kutta quadrature the state update used) and a quartic rate profile r(theta),
// theta = (s - t0) / (t1 - t0): the cubic through the flux at theta = 0, 1/3, 2/3, 1 plus the
// multiple of theta (theta - 1/3)(theta - 2/3)(theta - 1) that makes its integral exactly D.
// Arrivals are delivered from these profiles: every departed mass arrives once, whole, so
// sum x + sum y is conserved to rounding error whether or not the delays sit on the step grid.
//
// Positions are times s - d_ji. A position within the snap tolerance of a step boundary is that
// boundary, and a side says which limit is meant there: the flux jumps at s = 0 and wherever the
// rate changed, and those jumps are step boundaries.
#pragma once

#include <algorithm>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/meanfield/detail/transit_pairs.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

enum class Side { left, right };

// A position in the history: step index and theta in [0, 1]; step -1 is before time 0, where
// nothing departs.
struct HistoryPoint {
  Index step = -1;
  double theta = 0.0;
};

// The fluxes of one step for every pair in the history (arrays of at least
// pairs.in_history() entries: the fixed and the quadrature pairs), pair k's
// multiplied by rate[k] (the revision rate in force during the step for the population it
// belongs to).
struct StepFluxes {
  const double* start;       // theta = 0 (right limit)
  const double* third;       // theta = 1/3
  const double* two_thirds;  // theta = 2/3
  const double* end;         // theta = 1 (left limit)
  const double* mass;        // departed during the step (rate included)
  const double* rate;
};

class FluxHistory {
 public:
  FluxHistory(const TransitPairs& pairs, double snap_tolerance);

  void append(Time t0, Time t1, const StepFluxes& fluxes);
  Index steps() const { return count_; }

  // Where u lies, searching forward from step `from` (a point at or before u).
  HistoryPoint locate(Time u, Side side, HistoryPoint from) const;
  // Departure rates of group g's pairs at `at`; writes out[k] for k in the group's range.
  void rates(Index group, HistoryPoint at, double* out) const;
  // Mass of group g's pairs that departed between `from` and `to`; writes out[k] likewise.
  void delivered(Index group, HistoryPoint from, HistoryPoint to, double* out) const;
  // The same for one pair (a quadrature pair's node).
  double rate(Index pair, HistoryPoint at) const;
  double delivered(Index pair, HistoryPoint from, HistoryPoint to) const;
  // Lets the steps before `step` go (every reader has passed them).
  void forget_before(Index step);
  // Every step still kept that ends after now - span, as departures relative to `now` (the
  // end of the last step), pair k's entry at (from, to).
  void export_since(Time now, double span, TransitHistory& out) const;
  // Steps before the run's start (times < 0), from departures given that way.
  void append_before_start(const TransitHistory& before);

 private:
  static constexpr Index kStride = 6;  // c0..c4 of r(theta), then D
  // Steps live in a ring buffer of power-of-two capacity: memory follows the longest delay,
  // not the horizon, and stays warm in cache.
  std::size_t slot(Index step) const { return static_cast<std::size_t>(step) & mask_; }
  const double* profile(Index step, Index pair) const {
    return profiles_.data() + (slot(step) * stride_ + static_cast<std::size_t>(pair) * kStride);
  }
  double cumulative(Index step, Index pair, double theta) const;
  Time begin(Index step) const { return begin_[slot(step)]; }
  Time end(Index step) const { return end_[slot(step)]; }
  void grow();

  const TransitPairs& pairs_;
  double tolerance_;
  std::size_t stride_;  // numbers per step
  std::size_t mask_ = 0;
  Index base_ = 0;   // oldest step kept
  Index count_ = 0;  // steps appended so far
  std::vector<Time> begin_, end_;
  std::vector<double> profiles_;  // per slot, per delayed pair, kStride numbers
};

// The mean field's own departures, for a policy that continues them (rate_control.hpp).
class FluxHistoryView final : public TransitView {
 public:
  explicit FluxHistoryView(const FluxHistory& history) : history_(history) {}
  void set_now(Time t) { now_ = t; }
  void history(double span, TransitHistory& out) const override {
    history_.export_since(now_, span, out);
  }

 private:
  const FluxHistory& history_;
  Time now_ = 0.0;
};

// The lookups of every stage, inline: the solver's inner loop calls them per pair.
inline HistoryPoint FluxHistory::locate(Time u, Side side, HistoryPoint from) const {
  if (count_ == base_) return {};
  const Time origin = begin(std::max(base_, from.step));
  if (from.step < 0 &&
      (u < origin - tolerance_ || (u <= origin + tolerance_ && side == Side::left)))
    return {};
  Index q = std::max(from.step, base_);
  const Index last = steps() - 1;
  while (q < last && (u > end(q) + tolerance_ || (side == Side::right && u >= end(q) - tolerance_)))
    ++q;
  const Time t0 = begin(q), t1 = end(q);
  double theta = (u - t0) / (t1 - t0);
  if (u <= t0 + tolerance_) theta = 0.0;
  if (u >= t1 - tolerance_) theta = 1.0;
  return {q, std::clamp(theta, 0.0, 1.0)};
}

inline double FluxHistory::cumulative(Index step, Index pair, double theta) const {
  const double* c = profile(step, pair);
  if (theta <= 0.0) return 0.0;
  if (theta >= 1.0) return c[5];  // exactly the departed mass: every bit arrives once
  const double h = end(step) - begin(step);
  const double t = theta;
  return h * t * (c[0] + t * (c[1] / 2.0 + t * (c[2] / 3.0 + t * (c[3] / 4.0 + t * c[4] / 5.0))));
}

inline void FluxHistory::rates(Index group, HistoryPoint at, double* out) const {
  for (Index k = pairs_.group_begin(group); k < pairs_.group_end(group); ++k) out[k] = rate(k, at);
}

inline double FluxHistory::rate(Index pair, HistoryPoint at) const {
  if (at.step < 0) return 0.0;
  const double t = at.theta;
  const double* c = profile(at.step, pair);
  return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
}

inline void FluxHistory::delivered(Index group, HistoryPoint from, HistoryPoint to,
                                   double* out) const {
  for (Index k = pairs_.group_begin(group); k < pairs_.group_end(group); ++k)
    out[k] = delivered(k, from, to);
}

inline double FluxHistory::delivered(Index pair, HistoryPoint from, HistoryPoint to) const {
  if (to.step < 0) return 0.0;
  if (from.step < 0) from = {0, 0.0};  // steps are only forgotten once every reader is past them
  if (from.step == to.step)
    return cumulative(to.step, pair, to.theta) - cumulative(from.step, pair, from.theta);
  double mass = profile(from.step, pair)[5] - cumulative(from.step, pair, from.theta);
  for (Index q = from.step + 1; q < to.step; ++q) mass += profile(q, pair)[5];
  return mass + cumulative(to.step, pair, to.theta);
}

}  // namespace popsim
