// An upper bound on the Smith or pairwise total switch rate that follows count changes without
// recomputing the rates: ExactEngine's thinning (Lewis-Shedler) runs its residual exponential
// against lambda times this bound B and, at a candidate switch, recomputes the exact rate R
// and rejects the candidate when U B >= R (else U B is uniform on [0, R) and selects the pair as
// an exact draw would). Any B >= R that depends only on the past gives the exact law; a tight B
// rejects little. The bound starts at the exact total (start()) and grows per count change by
// a rigorous increment:
//
// Smith, total rho W with W = sum_i c_i g_i, g_i = sum_{j != i} [p_j - p_i]_+ (c: in-game
// counts). A count change of strategy k moves the payoffs by the column step Delta (linear: +-
// A_.k / N; congestion: the payoffs on k's resource), so each gain moves by
//   [p_j + Delta_j - p_i - Delta_i]_+ <= [p_j - p_i]_+ + s,  s = max Delta - min Delta
// (the kernel's change_bounded() returns s), and each g_i by at most (n - 1) s. Then
//   one agent joins k:  W' <= sum_i c_i (g_i + (n - 1) s) + g'_k <= W + C (n - 1) s + (n - 1) D'
//   (C: the in-game agents before; g'_k <= (n - 1) (max p' - min p') <= (n - 1) D'),
//   one agent leaves k: W' <= sum_i c'_i (g_i + (n - 1) s) <= W + C (n - 1) s
//   (c' <= c and g >= 0 drop the leaver's own g_k),
// with D a bound on the spread max p - min p: exact at start(), D' = D + s per change.
//
// Pairwise, total (rho / S) V with V = sum_{i,j} c_i c_j [p_j - p_i]_+ and S the in-game agents
// (x_j / s = c_j / S). Each pair's gain moves by at most s as above and there are at most S^2
// ordered pairs of agents, so
//   one agent joins k:  V' = sum_{i,j} c_i c_j f'_ij + sum_j c_j f'_kj + sum_i c_i f'_ik
//                         <= V + S^2 s + 2 S D'   (f' the new gains, f'_kk = 0),
//   one agent leaves k: V' <= sum_{i,j} c_i c_j f'_ij <= V + S^2 s   (c' <= c, f' >= 0),
// and the rate bound is rho V' / S' with S' = S +- 1 exact (rho / S only falls when one joins).
//
// Rounding: the float gains and totals carry relative errors of a few n eps, and the float
// payoff steps differ from Delta by a few eps |p| (the kernels add that to s); every bound
// increment is therefore taken 1 + kSlack times larger (kSlack far above n eps for any n that
// runs), so that the float exact total never exceeds the float bound
// (tests/agents/rate_bound_test.cpp checks it on long random sequences).
#pragma once

#include <algorithm>

#include "popsim/agents/detail/gap_rates.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/protocols/pairwise.hpp"
#include "popsim/model/protocols/smith.hpp"

namespace popsim {

// Which total a rate kernel computes: Smith's sum of gains (kSmith), pairwise's sum of gains
// weighted by the destination's count (kPairwise), or another (kNone: no bound, the engine
// recomputes per event).
enum class GainTotal { kNone, kSmith, kPairwise };

template <class Rates>
inline constexpr GainTotal kGainTotalOf = GainTotal::kNone;
template <>
inline constexpr GainTotal kGainTotalOf<Smith::Kernel> = GainTotal::kSmith;
template <>
inline constexpr GainTotal kGainTotalOf<Pairwise::Kernel> = GainTotal::kPairwise;
template <>
inline constexpr GainTotal kGainTotalOf<GapRates<false>> = GainTotal::kSmith;
template <>
inline constexpr GainTotal kGainTotalOf<GapRates<true>> = GainTotal::kPairwise;

template <bool Pairwise>
class RateBound {
 public:
  static constexpr double kSlack = 1e-12;

  explicit RateBound(double rho) : rho_(rho) {}

  // The exact state: total rate `rate` without lambda (rho W, or rho V / S), `in_game` agents
  // (S), the payoffs' spread max p - min p.
  void start(double rate, double in_game, double spread) {
    const double weight = Pairwise ? rate * in_game : rate;
    weight_ = rho_ > 0.0 ? weight / rho_ : 0.0;
    in_game_ = in_game;
    spread_ = spread;
  }

  // One agent joins (+1) or leaves (-1) a strategy whose payoff step has spread s; n the
  // number of strategies.
  void changed(int delta, double s, Index n) {
    const double others = static_cast<double>(n - 1);
    const double before = in_game_;
    spread_ += s;
    double grow;
    if constexpr (Pairwise)
      grow = before * before * s + (delta > 0 ? 2.0 * before * spread_ : 0.0);
    else
      grow = before * others * s + (delta > 0 ? others * spread_ : 0.0);
    weight_ = (weight_ + grow) * (1.0 + kSlack);
    spread_ *= 1.0 + kSlack;
    in_game_ += delta;
  }

  // The bound on the total rate without lambda (rho W, or rho V / S).
  double rate() const {
    if constexpr (Pairwise)
      return in_game_ > 0.0 ? rho_ * weight_ / in_game_ : 0.0;
    else
      return rho_ * weight_;
  }

 private:
  double rho_;
  double weight_ = 0.0;   // the bound on W or V
  double in_game_ = 0.0;  // S, exact (an integer)
  double spread_ = 0.0;   // the bound on max p - min p
};

}  // namespace popsim
