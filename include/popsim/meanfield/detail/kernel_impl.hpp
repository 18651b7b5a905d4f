// Definitions of the Kernel template (kernel.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "popsim/core/error.hpp"

namespace popsim::meanfield_detail {

// -1, 0 or 1; values within `band` of 0 are 0 (p_j - p_i at rounding level says nothing).
inline int sign(double v, double band) {
  return (v > band) - (v < -band);
}

// The rounding band of the switching functions at payoffs p (finite: the field checks them).
template <class GameT, class ProtocolT, int Size>
double Kernel<GameT, ProtocolT, Size>::switching_band(const Vector& p) const {
  double largest = 0.0;
  for (Index i = 0; i < n(); ++i) largest = std::max(largest, std::abs(p[i]));
  return kSwitchingBand * largest;
}

template <class GameT, class ProtocolT, int Size>
Kernel<GameT, ProtocolT, Size>::Kernel(const GameT& game, const ProtocolT& protocol,
                                       const KernelSetup& setup, const Vector& x0,
                                       RateControl& rates, const MeanfieldOptions& options,
                                       SampleSink sink, const TransitHistory* before,
                                       const Vector& y0, const Vector& y_arrival)
    : field_(game, protocol, setup.pairs),
      setup_(setup),
      pairs_(setup.pairs),
      rates_(rates),
      options_(options),
      sink_(sink),
      history_(setup.pairs, setup.tol.snap),
      view_(history_),
      // Steps never exceed the smallest delay: every arrival then reads a completed step.
      planner_(std::min(options.step, setup.pairs.max_step()), options.output_step, options.horizon,
               setup.tol.merge),
      x_(x0),
      initial_(setup.pairs, y0, y_arrival) {
  for (int q = 0; q < rates.populations(); ++q) lambda_.push_back(rates.lambda(q));
  transit_.resize(lambda_.size());
  set_pair_rates();
  const Index n = pairs_.strategies(), all = pairs_.size(), delayed = pairs_.delayed();
  for (FluxEvaluation* e : {&cur_, &s2_, &s3_, &s4_, &end_, &third_, &two_thirds_, &dense_})
    e->resize(n, all);
  for (Vector* v : {&x_new_, &y_to_, &k1_, &k2_, &k3_, &k4_, &k_end_}) v->setZero(n);
  for (Vector* v : {&y_, &y_carry_, &r1_, &r2_, &r4_, &arrived_}) v->setZero(delayed);
  mass_.setZero(all);
  const auto switches = static_cast<Index>(setup.switches.size());
  for (Vector* g : {&g_cur_, &g_end_, &g_third_, &g_two_thirds_}) g->setZero(switches);
  interior_ = delayed > 0 || (options.locate_kinks && switches > 0);
  last_kink_.assign(setup.switches.size(), -std::numeric_limits<Time>::infinity());
  cursor_.assign(static_cast<std::size_t>(pairs_.groups()), HistoryPoint{});
  target_ = cursor_;
  reader_cursor_.assign(pairs_.readers().size(), HistoryPoint{});
  reader_target_ = reader_cursor_;
  for (Vector* z : {&z_, &z_new_}) z->setZero(pairs_.chain_stages());
  if (!pairs_.chains().empty()) {
    r3_.setZero(delayed);
    r_end_.setZero(delayed);
    // Chains of the same rate and length (fig1's delays |i - j| have two) share a propagator,
    // computed once for each new step length.
    for (const TransitChain& c : pairs_.chains()) {
      std::size_t s = 0;
      while (s < chain_steppers_.size() &&
             !(chain_steppers_[s].rate() == c.rate && chain_steppers_[s].stages() == c.stages))
        ++s;
      if (s == chain_steppers_.size()) chain_steppers_.emplace_back(c.rate, c.stages);
      stepper_of_.push_back(s);
    }
    chain_step_.assign(chain_steppers_.size(), nullptr);
    chain_work_.setZero(4 * static_cast<Index>(pairs_.chains().size()));
  }
  if (before != nullptr && before->intervals() > 0 && delayed > 0) start_in_transit(*before);
  if (!initial_.empty()) {
    initial_.transit(y_);
    initial_.stages(z_);
  }
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::deliver_point_arrivals(Time t) {
  const std::vector<InitialArrivals::Point>& points = initial_.points();
  if (next_point_ == points.size() || points[next_point_].time > t + setup_.tol.merge) return;
  for (; next_point_ < points.size() && points[next_point_].time <= t + setup_.tol.merge;
       ++next_point_) {
    const InitialArrivals::Point& p = points[next_point_];
    x_[pairs_[p.pair].to] += p.mass;
    y_[p.pair] -= p.mass;
  }
  // The state jumps: evaluate the flux again, and take the switching functions' signs after the
  // jump as the new reference (a sign the jump changes is no crossing inside a step).
  cur_.x = x_;
  field_.evaluate(cur_, t);
  if (options_.locate_kinks) {
    switching(cur_, g_cur_);
    band_ = switching_band(cur_.p);
    for (Index m = 0; m < g_cur_.size(); ++m) {
      const int s = sign(g_cur_[m], band_);
      if (s != 0) sign_[static_cast<std::size_t>(m)] = s;
    }
  }
  register_offsets(t, setup_.jump_offsets);
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::start_in_transit(const TransitHistory& before) {
  history_.append_before_start(before);
  for (Index g = 0; g < pairs_.groups(); ++g) {
    const auto gi = static_cast<std::size_t>(g);
    cursor_[gi] = history_.locate(-pairs_.group_delay(g), Side::right, HistoryPoint{});
    target_[gi] = history_.locate(0.0, Side::left, cursor_[gi]);
    history_.delivered(g, cursor_[gi], target_[gi], y_.data());
  }
}

template <class GameT, class ProtocolT, int Size>
MeanfieldStats Kernel<GameT, ProtocolT, Size>::run() {
  if constexpr (Size > 0)
    return run_flattened();
  else
    return integrate();
}

template <class GameT, class ProtocolT, int Size>
MeanfieldStats Kernel<GameT, ProtocolT, Size>::run_flattened() {
  return integrate();
}

template <class GameT, class ProtocolT, int Size>
MeanfieldStats Kernel<GameT, ProtocolT, Size>::integrate() {
  cur_.x = x_;
  field_.evaluate(cur_, 0.0);
  switching(cur_, g_cur_);
  band_ = switching_band(cur_.p);
  sign_.assign(setup_.switches.size(), 0);
  for (Index m = 0; m < g_cur_.size(); ++m)
    sign_[static_cast<std::size_t>(m)] = sign(g_cur_[m], band_);
  register_offsets(0.0, setup_.jump_offsets);  // the flux jumps from 0 at s = 0
  for (const InitialArrivals::Point& p : initial_.points()) planner_.add_breakpoint(p.time);
  emit(0.0);
  while (!planner_.finished()) {
    const Time t0 = planner_.now();
    Index kink = -1;
    const Time t1 = step_from(t0, planner_.planned_end(), kink);
    accept(t0, t1);
    deliver_point_arrivals(t1);
    after_step(t1, kink);
  }
  return stats_;
}

// Attempts the step [t0, planned]; when a switching function changes sign inside, redoes it
// ending at the estimated kink. Returns the end of the attempt to accept; `kink` is the
// function whose kink the step ends on, or -1.
template <class GameT, class ProtocolT, int Size>
Time Kernel<GameT, ProtocolT, Size>::step_from(Time t0, Time planned, Index& kink) {
  constexpr int kMaxRedos = 8;
  Time t1 = planned;
  for (int redo = 0;; ++redo) {
    attempt(t0, t1);
    if (!options_.locate_kinks) return t1;
    const Crossing c = earliest_crossing(t0, t1);
    if (c.function < 0) return t1;
    const double h = t1 - t0;
    if ((1.0 - c.theta) * h <= setup_.tol.kink || redo == kMaxRedos) {
      kink = c.function;
      return t1;
    }
    // If the estimate falls short (the dense output is least accurate across a kink), the next
    // step finds the kink just after its start, where the estimate is good, and lands on it.
    t1 = t0 + c.theta * h;
    ++stats_.rejected;
  }
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::stage(const Vector& slope, double fraction, double h,
                                           FluxEvaluation& e, Time t) {
  const double step = fraction * h;
  const double* x = x_.data();
  const double* k = slope.data();
  double* out = e.x.data();
  for (Index i = 0; i < n(); ++i) out[i] = x[i] + step * k[i];
  field_.evaluate(e, t);
}

// Arrival rates at the stage times of [t0, t1] for every delayed pair (r1_: start, right limit;
// r2_: midpoint; r4_: end, left limit), and where each group's delivery will end (target_).
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::read_arrival_rates(Time t0, Time mid, Time t1) {
  for (Index g = 0; g < pairs_.groups(); ++g) {
    const double d = pairs_.group_delay(g);
    const auto gi = static_cast<std::size_t>(g);
    const HistoryPoint p1 = history_.locate(t0 - d, Side::right, cursor_[gi]);
    const HistoryPoint p2 = history_.locate(mid - d, Side::right, p1);
    target_[gi] = history_.locate(t1 - d, Side::left, p2);
    history_.rates(g, p1, r1_.data());
    history_.rates(g, p2, r2_.data());
    history_.rates(g, target_[gi], r4_.data());
  }
  // Quadrature pairs: the weighted sum over their nodes' lags.
  for (Index k = pairs_.grouped(); k < pairs_.in_history(); ++k) r1_[k] = r2_[k] = r4_[k] = 0.0;
  for (std::size_t m = 0; m < pairs_.readers().size(); ++m) {
    const TransitReader& node = pairs_.readers()[m];
    const HistoryPoint p1 = history_.locate(t0 - node.lag, Side::right, reader_cursor_[m]);
    const HistoryPoint p2 = history_.locate(mid - node.lag, Side::right, p1);
    reader_target_[m] = history_.locate(t1 - node.lag, Side::left, p2);
    r1_[node.pair] += node.weight * history_.rate(node.pair, p1);
    r2_[node.pair] += node.weight * history_.rate(node.pair, p2);
    r4_[node.pair] += node.weight * history_.rate(node.pair, reader_target_[m]);
  }
  if (!initial_.empty()) {
    initial_.add_rates(t0, false, r1_.data());
    initial_.add_rates(mid, false, r2_.data());
    initial_.add_rates(t1, true, r4_.data());
  }
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::chain_arrivals(const Vector& z, Vector& r) const {
  for (const TransitChain& c : pairs_.chains()) r[c.pair] = c.rate * z[c.first + c.stages - 1];
}

// The chains step exactly (chain_stepper.hpp). Inside the step the stages the field's stages 2-4
// read are the classical Runge-Kutta stages of w = E(t0 - t) z, which moves only by the forcing
// (Lawson's integrating factor): z_2 = E(h/2) (z + h/2 e_1 phi_1), z_3 = E(h/2) z + h/2 e_1 phi_2,
// z_4 = E(h) z + h E(h/2) e_1 phi_3, so the coupled step of x and w is the classical fourth-order
// one. The step's end is the exact solution for the departure flux that the step's departed
// mass integrates (the quadratic through phi_1, (phi_2 + phi_3) / 2, phi_4).
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::chain_stage(int s, double h, const FluxEvaluation& e) {
  const std::vector<TransitChain>& chains = pairs_.chains();
  for (std::size_t ci = 0; ci < chains.size(); ++ci) {
    const TransitChain& c = chains[ci];
    const ChainStep& step = *chain_step_[stepper_of_[ci]];
    const double* z = z_.data() + c.first;
    const int last = c.stages - 1;
    const double phi = pair_rate_[c.pair] * e.q[c.pair];
    // kept: phi_1, phi_2, phi_3 and the last stage of E(h/2) z.
    double* kept = chain_work_.data() + 4 * ci;
    if (s < 4) kept[s - 1] = phi;
    if (s == 1) {
      kept[3] = step.half.stage(z, last);
      r2_[c.pair] = c.rate * (kept[3] + 0.5 * h * phi * step.half.from_first(last));
    } else if (s == 2) {
      r3_[c.pair] = c.rate * (kept[3] + (last == 0 ? 0.5 * h * phi : 0.0));
    } else if (s == 3) {
      r4_[c.pair] = c.rate * (step.full.stage(z, last) + h * phi * step.half.from_first(last));
    } else {
      // What left the stages: the mass before plus the departed less the mass after, so the
      // chain's mass changes by exactly departed minus arrived.
      const double drop = chain_steppers_[stepper_of_[ci]].advance(
          step, z, kept[0], 0.5 * (kept[1] + kept[2]), phi, z_new_.data() + c.first);
      arrived_[c.pair] = mass_[c.pair] + drop;
    }
  }
}

// One RK4 step [t0, t1] from the current state, not yet committed: fills x_new_, mass_,
// arrived_, end_ (the evaluation at x_new_) and k_end_ (dx/dt there, left limit).
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::attempt(Time t0, Time t1) {
  const double h = t1 - t0;
  const Time mid = t0 + 0.5 * h;
  read_arrival_rates(t0, mid, t1);
  const double* r1 = r1_.data();
  const double* r2 = r2_.data();
  const double* r3 = r2;  // the history gives stages 2 and 3 the same rates; chains do not
  const double* r4 = r4_.data();
  const bool chains = !pairs_.chains().empty();
  if (chains) {
    r3_ = r2_;
    r3 = r3_.data();
    for (std::size_t s = 0; s < chain_steppers_.size(); ++s)
      chain_step_[s] = &chain_steppers_[s].at(h);
    chain_arrivals(z_, r1_);
  }
  field_.derivative(cur_, pair_rate_, r1, k1_);
  if (chains) chain_stage(1, h, cur_);
  stage(k1_, 0.5, h, s2_, mid);
  field_.derivative(s2_, pair_rate_, r2, k2_);
  if (chains) chain_stage(2, h, s2_);
  stage(k2_, 0.5, h, s3_, mid);
  field_.derivative(s3_, pair_rate_, r3, k3_);
  if (chains) chain_stage(3, h, s3_);
  stage(k3_, 1.0, h, s4_, t1);
  field_.derivative(s4_, pair_rate_, r4, k4_);

  for (Index k = 0; k < pairs_.size(); ++k) {
    const double w = pair_rate_[k] * h / 6.0;
    mass_[k] = w * (cur_.q[k] + 2.0 * (s2_.q[k] + s3_.q[k]) + s4_.q[k]);
  }
  for (Index g = 0; g < pairs_.groups(); ++g) {
    const auto gi = static_cast<std::size_t>(g);
    history_.delivered(g, cursor_[gi], target_[gi], arrived_.data());
  }
  for (Index k = pairs_.grouped(); k < pairs_.in_history(); ++k) arrived_[k] = 0.0;
  for (std::size_t m = 0; m < pairs_.readers().size(); ++m) {
    const TransitReader& node = pairs_.readers()[m];
    arrived_[node.pair] +=
        node.weight * history_.delivered(node.pair, reader_cursor_[m], reader_target_[m]);
  }
  if (!initial_.empty()) initial_.add_delivered(t0, t1, arrived_.data());
  if (chains) chain_stage(4, h, s4_);  // after mass_: it delivers by balance
  // The update moves exactly the departed and the delivered masses.
  pairs_.balance(x_.data(), mass_.data(), arrived_.data(), x_new_.data());
  std::copy_n(x_new_.data(), n(), end_.x.data());
  field_.evaluate(end_, t1);
  if (chains) {
    r_end_ = r4_;
    chain_arrivals(z_new_, r_end_);
    r4 = r_end_.data();
  }
  field_.derivative(end_, pair_rate_, r4, k_end_);
  if (!interior_) return;
  // The dense output at theta = 1/3 and 2/3: the history profile's interior nodes, and extra
  // samples for the kink search (two sign changes inside one step cancel at its ends).
  dense_state(1.0 / 3.0, h, third_.x);
  field_.evaluate(third_, t0 + h / 3.0);
  dense_state(2.0 / 3.0, h, two_thirds_.x);
  field_.evaluate(two_thirds_, t0 + 2.0 * h / 3.0);
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::dense_state(double theta, double h, Vector& out) const {
  const HermiteWeights w(theta);
  const double wb = w.b * h, wd = w.d * h;
  const double *x0 = x_.data(), *k0 = k1_.data(), *x1 = x_new_.data(), *k1 = k_end_.data();
  double* o = out.data();
  // Summed left to right, as Eigen evaluates the expression w.a x0 + ... (the outputs' bytes).
  for (Index i = 0; i < n(); ++i) o[i] = ((w.a * x0[i] + wb * k0[i]) + w.c * x1[i]) + wd * k1[i];
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::block_averages(const Vector& x, const Vector& p,
                                                    std::vector<double>& out) const {
  // Without an average no switching function reads `out`; with one every entry is written.
  if (out.size() != lambda_.size()) out.assign(lambda_.size(), 0.0);
  if (!setup_.uses_average) return;
  if (lambda_.size() == 1) {
    out[0] = in_game_average(x, p);
    return;
  }
  for (int q = 0; q < setup_.layout.populations(); ++q) {
    const Block& b = setup_.layout.block(q);
    out[static_cast<std::size_t>(q)] =
        in_game_average(x.segment(b.offset, b.size), p.segment(b.offset, b.size));
  }
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::switching(const FluxEvaluation& e, Vector& g) const {
  block_averages(e.x, e.p, averages_);
  for (std::size_t m = 0; m < setup_.switches.size(); ++m) {
    const SwitchingFunction& f = setup_.switches[m];
    g[static_cast<Index>(m)] =
        switching_value(f, e.p, averages_[static_cast<std::size_t>(f.block)]);
  }
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::set_pair_rates() {
  pair_rate_.resize(pairs_.size());
  for (Index k = 0; k < pairs_.size(); ++k)
    pair_rate_[k] =
        lambda_[static_cast<std::size_t>(setup_.pair_population[static_cast<std::size_t>(k)])];
}

template <class GameT, class ProtocolT, int Size>
double Kernel<GameT, ProtocolT, Size>::transit_of_population(int population) const {
  double sum = 0.0;
  for (Index k = 0; k < pairs_.delayed(); ++k)
    if (setup_.pair_population[static_cast<std::size_t>(k)] == population) sum += y_[k];
  return sum;
}

// The first sign change of a switching function inside the attempted step, looked for at
// theta = 0, 1/3, 2/3, 1 against the function's last sign outside the rounding band (a value
// that only enters the band is no crossing: at an equilibrium p_j - p_i is rounding noise).
// Crossings within the kink tolerance of t0 are kinks already landed on: noted, not redone.
template <class GameT, class ProtocolT, int Size>
typename Kernel<GameT, ProtocolT, Size>::Crossing Kernel<GameT, ProtocolT, Size>::earliest_crossing(
    Time t0, Time t1) {
  switching(end_, g_end_);
  switching(third_, g_third_);
  switching(two_thirds_, g_two_thirds_);
  Crossing best;
  const double h = t1 - t0;
  for (Index m = 0; m < g_end_.size(); ++m) {
    const double g[4] = {g_cur_[m], g_third_[m], g_two_thirds_[m], g_end_[m]};
    const int before = sign_[static_cast<std::size_t>(m)];
    int k = 0;
    while (k < 4 && (before == 0 || sign(g[k], band_) != -before)) ++k;
    if (k == 4) continue;
    // Between the sample before (own sign or in the band) and sample k (the other sign).
    const double lo = k == 0 ? 0.0 : (k - 1) / 3.0;
    const bool at_lo = k == 0 || sign(g[k - 1], band_) == 0;
    const double theta = at_lo ? lo : crossing_theta(m, lo, g[k - 1], k / 3.0, g[k], h);
    if (theta * h <= setup_.tol.kink) {
      note_kink(m, t0);  // just after the previous step's end: count it as landed there
      continue;
    }
    if (best.function < 0 || theta < best.theta) best = {m, theta};
  }
  return best;
}

// After an accepted step: each function's last sign outside the band.
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::remember_signs() {
  for (Index m = 0; m < g_end_.size(); ++m)
    for (const Vector* g : {&g_cur_, &g_third_, &g_two_thirds_, &g_end_}) {
      const int s = sign((*g)[m], band_);
      if (s != 0) sign_[static_cast<std::size_t>(m)] = s;
    }
}

// Illinois regula falsi for g_m along the dense output of the attempted step, on [lo, hi]
// where g_m changes sign.
template <class GameT, class ProtocolT, int Size>
double Kernel<GameT, ProtocolT, Size>::crossing_theta(Index m, double lo, double g_lo, double hi,
                                                      double g_hi, double h) {
  const SwitchingFunction& f = setup_.switches[static_cast<std::size_t>(m)];
  double theta = hi;
  int side = 0;
  for (int it = 0; it < 60 && (hi - lo) * h > 0.01 * setup_.tol.kink; ++it) {
    theta = (g_lo * hi - g_hi * lo) / (g_lo - g_hi);
    dense_state(theta, h, dense_.x);
    field_.payoff(dense_.x, dense_.p, planner_.now() + theta * h);
    block_averages(dense_.x, dense_.p, averages_);
    const double g = switching_value(f, dense_.p, averages_[static_cast<std::size_t>(f.block)]);
    if (g * g_hi > 0.0) {
      hi = theta;
      g_hi = g;
      if (side == -1) g_lo *= 0.5;
      side = -1;
    } else if (g * g_lo > 0.0) {
      lo = theta;
      g_lo = g;
      if (side == 1) g_hi *= 0.5;
      side = 1;
    } else {
      break;
    }
  }
  return theta;
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::accept(Time t0, Time t1) {
  if (pairs_.in_history() > 0) store_history(t0, t1);
  for (std::size_t g = 0; g < cursor_.size(); ++g) cursor_[g] = target_[g];
  reader_cursor_ = reader_target_;
  // Compensated (Kahan) update: y is a running balance of many small masses, and a transit
  // that has emptied should read 0, not the rounding residue of everything that went through.
  for (Index k = 0; k < pairs_.delayed(); ++k) {
    const double change = (mass_[k] - arrived_[k]) - y_carry_[k];
    const double sum = y_[k] + change;
    y_carry_[k] = (sum - y_[k]) - change;
    y_[k] = sum;
  }
  // A chain's transit (the balance above) is its stages' mass (and its point masses of
  // initial.y_arrival not yet delivered).
  if (!pairs_.chains().empty()) z_.swap(z_new_);  // every attempt writes all of z_new_
  x_.swap(x_new_);                                // every attempt writes all of x_new_
  swap(cur_, end_);
  if (options_.locate_kinks) {
    remember_signs();
    g_cur_.swap(g_end_);
    band_ = switching_band(cur_.p);
  }
  Index oldest = history_.steps();
  for (const HistoryPoint& c : cursor_) oldest = std::min(oldest, std::max<Index>(c.step, 0));
  for (const HistoryPoint& c : reader_cursor_)
    oldest = std::min(oldest, std::max<Index>(c.step, 0));
  history_.forget_before(oldest);
  ++stats_.steps;
}

// The departure profile of the accepted step: fluxes at theta = 0, 1/3, 2/3, 1 and the
// departed masses.
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::store_history(Time t0, Time t1) {
  history_.append(t0, t1,
                  StepFluxes{cur_.q.data(), third_.q.data(), two_thirds_.q.data(), end_.q.data(),
                             mass_.data(), pair_rate_.data()});
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::after_step(Time t1, Index kink) {
  check_state(t1);
  Time output_time = 0.0;
  const bool output = planner_.advance(t1, output_time);
  if (kink >= 0) note_kink(kink, t1);
  if (lambda_.size() == 1) {
    transit_[0] = y_.sum();
  } else {
    for (std::size_t q = 0; q < lambda_.size(); ++q)
      transit_[q] = transit_of_population(static_cast<int>(q));
  }
  view_.set_now(t1);
  if (rates_.observe(t1, x_, cur_.p, transit_.data(), lambda_.size() == 1 ? &view_ : nullptr)) {
    for (std::size_t q = 0; q < lambda_.size(); ++q)
      lambda_[q] = rates_.lambda(static_cast<int>(q));
    set_pair_rates();
    register_offsets(t1, setup_.jump_offsets);  // departures jump here, arrivals later
  }
  if (output) emit(output_time);
}

// The classical RK4 step is explicit: when lambda times the switch-rate sensitivity times the
// step is far beyond 1 it is unstable and the shares swing to large negative values or
// overflow, without any other sign. Rounding alone leaves shares above -1e-12 (observed
// minimum -2e-18), so -1e-6 separates the two with room on both sides.
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::check_state(Time t) const {
  constexpr double kLowestShare = -1e-6;
  // Every entry at least kLowestShare (false for a NaN) and none +infinity: the common case
  // in one pass, without Eigen's reductions' set-up for a few entries.
  bool fine = true;
  for (const Vector* v : {&x_, &y_})
    for (Index i = 0; i < v->size(); ++i) {
      const double s = (*v)[i];
      fine = fine && s >= kLowestShare && s < std::numeric_limits<double>::infinity();
    }
  if (!fine) left_state_space(t);
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::left_state_space(Time t) const {
  constexpr double kLowestShare = -1e-6;
  const bool finite = x_.allFinite() && y_.allFinite();
  const double lowest = std::min(x_.minCoeff(), y_.size() > 0 ? y_.minCoeff() : 0.0);
  if (finite && lowest >= kLowestShare) return;
  std::string state, rates;
  for (Index i = 0; i < x_.size(); ++i) state += (i ? ", " : "") + fmt::format("{:.6g}", x_[i]);
  for (std::size_t q = 0; q < lambda_.size(); ++q)
    rates += (q ? ", " : "") + fmt::format("{:.6g}", lambda_[q]);
  if (lambda_.size() > 1) rates = "(" + rates + ")";
  throw RuntimeFailure(fmt::format(
      "mean field: the solution left the state space at t = {:.9g} (x = ({}), lowest share "
      "{:.3g}): the integration is unstable at lambda = {} with steps of {:.3g}; set a "
      "smaller meanfield.step (or check the payoff map for non-finite values)",
      t, state, finite ? lowest : std::nan(""), rates, options_.step));
}

// A kink of switching function m at t: its delayed echoes become breakpoints (once, however
// many steps see it).
template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::note_kink(Index m, Time t) {
  Time& last = last_kink_[static_cast<std::size_t>(m)];
  if (std::abs(t - last) <= 2.0 * setup_.tol.kink) return;
  last = t;
  ++stats_.kinks;
  register_offsets(t, setup_.kink_offsets[static_cast<std::size_t>(m)]);
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::register_offsets(Time t, const std::vector<double>& offsets) {
  for (double d : offsets) planner_.add_breakpoint(t + d);
}

template <class GameT, class ProtocolT, int Size>
void Kernel<GameT, ProtocolT, Size>::emit(Time t) {
  y_to_.setZero();
  for (Index k = 0; k < pairs_.delayed(); ++k) y_to_[pairs_[k].to] += y_[k];
  sink_(MeanfieldSample{t, x_, y_to_, lambda_});
}

}  // namespace popsim::meanfield_detail
