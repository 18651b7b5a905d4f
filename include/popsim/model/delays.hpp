// Transit delays: d(j, i) is the mean time an agent switching from j to i spends out of the
// game. Finite, non-negative, zero diagonal (check_problem_structure). The time itself follows a
// law (model/transit_law.hpp): one for every pair, with per-pair overrides; `fixed` by default
// (exactly d_ji). A move may be forbidden (moves between populations always are): its switch
// probability is zero in every protocol, the agent stays where it is (the other moves keep
// their probabilities: no renormalisation).
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/transit_law.hpp"

namespace popsim {

// The law of the switches from -> to, replacing the default one.
struct PairLaw {
  Index from = 0;
  Index to = 0;
  TransitLaw law;
};

struct Delays {
  Matrix d;  // d(j, i) = mean transit time of a switch j -> i
  // forbidden[j * n + i] != 0: no agent ever switches j -> i. Empty: every move is allowed.
  std::vector<char> forbidden;
  TransitLaw law;                  // of every pair without an override
  std::vector<PairLaw> pair_laws;  // the overrides; a pair at most once

  bool allowed(Index from, Index to) const {
    return forbidden.empty() || forbidden[static_cast<std::size_t>(from * d.rows() + to)] == 0;
  }
  // Marks from -> to forbidden.
  void forbid(Index from, Index to);
  const TransitLaw& law_of(Index from, Index to) const;
  // Every allowed move with a positive delay takes exactly d_ji (the paper's model).
  bool all_fixed() const;

  static Delays matrix(Matrix d);                 // fixed d_ji as given
  static Delays abs_diff(Index n, double scale);  // d_ji = scale * |i - j|
  static Delays uniform(Index n, double value);   // d_ji = value for j != i
  static Delays none(Index n);                    // no transit at all

  // The quantile of a random transit time that stands in for it where the analysis and the rate
  // policies need a delay (d_max, Algorithm 1's M, the policies' periods): 99% of the agents
  // that departed at a rate change have arrived that long after it.
  static constexpr double kReachQuantile = 0.99;
  // d_ji for a fixed law, the end of the support of a bounded one, its kReachQuantile quantile
  // for an unbounded one.
  double reach(Index from, Index to) const;

  Index size() const { return d.rows(); }
  // The longest reach among the allowed moves (for fixed laws: the longest delay).
  double max() const;
  // d_i = sum_j reach(j, i) over the allowed moves j -> i, the total delay into i (used by the
  // paper's constant M).
  Vector into_totals() const;
};

}  // namespace popsim
