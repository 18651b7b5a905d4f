// Payoffs p = F(c / N) kept current while counts change one agent at a time, so that an event
// costs O(n) (linear games: one column of A) or O(1) (congestion games: p_i depends on x_i
// only) instead of a full evaluation. reset() recomputes from the counts exactly as
// Game::payoff does, which the simulator calls at every output and control time so that
// rounding never accumulates.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/game.hpp"

namespace popsim {

// What both kernels share: the game, N, and the exact recomputation from the counts.
template <class GameModel>
class PayoffsFromCounts {
 public:
  PayoffsFromCounts(const GameModel& game, Count population)
      : game_(game),
        population_(static_cast<double>(population)),
        shares_(game.size()),
        p_(game.size()) {}

  void reset(Index n, const Count* counts) {
    for (Index k = 0; k < n; ++k) shares_[k] = static_cast<double>(counts[k]) / population_;
    game_.payoff(shares_, p_);
  }
  const Vector& p() const { return p_; }

 protected:
  GameModel game_;
  double population_;
  Vector shares_;
  Vector p_;
};

class LinearPayoffs : public PayoffsFromCounts<LinearGame> {
 public:
  LinearPayoffs(const LinearGame& game, Count population)
      : PayoffsFromCounts(game, population),
        column_step_(game.A / population_),
        step_spread_(game.size()) {
    // |p_i| <= max |A| + max |c| (p = A x + c, x >= 0 summing to at most 1): a float step
    // p_i + a_i differs from a_i by about eps |p_i + a_i| / 2 at most; 4 eps times that bound
    // covers both ends of the spread with room to spare.
    const double magnitude = game.A.size() > 0 ? game.A.cwiseAbs().maxCoeff() : 0.0;
    const double offset = game.c.size() > 0 ? game.c.cwiseAbs().maxCoeff() : 0.0;
    const double rounding = 4.0 * std::numeric_limits<double>::epsilon() * (magnitude + offset);
    for (Index k = 0; k < game.size(); ++k)
      step_spread_[k] = column_step_.col(k).maxCoeff() - column_step_.col(k).minCoeff() + rounding;
  }

  // One agent more (delta = +1) or fewer (delta = -1) playing k; `count` is the new count; n
  // the number of strategies (a compile-time constant in fixed-size simulators).
  void change(Index n, Index k, Count /*count*/, int delta) {
    const double* column = column_step_.col(k).data();
    double* p = p_.data();
    if (delta > 0)
      for (Index i = 0; i < n; ++i) p[i] += column[i];
    else
      for (Index i = 0; i < n; ++i) p[i] -= column[i];
  }
  // The same, returning a bound on the spread max_i dp_i - min_i dp_i of the payoff change
  // (RateBound: every gain p_j - p_i moves by at most that).
  double change_bounded(Index n, Index k, Count count, int delta) {
    change(n, k, count, delta);
    return step_spread_[k];
  }

 private:
  Matrix column_step_;  // A / N: the payoff change when one agent joins strategy k
  Vector step_spread_;  // max - min of column k of A / N, plus the float steps' rounding
};

// A linear game whose columns are mostly zero (a cyclic game, local interaction): a count
// change moves only the payoffs of its column's nonzero rows, each by the same step as
// LinearPayoffs, and reports each one to `changed` (for the incremental rates, GainTreeRates).
class SparseLinearPayoffs : public PayoffsFromCounts<LinearGame> {
 public:
  SparseLinearPayoffs(const LinearGame& game, Count population)
      : PayoffsFromCounts(game, population) {
    const Matrix step = game.A / population_;
    start_.push_back(0);
    for (Index k = 0; k < step.cols(); ++k) {
      for (Index i = 0; i < step.rows(); ++i) {
        if (step(i, k) == 0.0) continue;
        row_.push_back(i);
        step_.push_back(step(i, k));
      }
      start_.push_back(row_.size());
    }
  }

  // The most nonzero entries in a column of A: the payoffs one count change moves.
  static Index max_column_entries(const LinearGame& game) {
    Index most = 0;
    for (Index k = 0; k < game.A.cols(); ++k)
      most = std::max(most, static_cast<Index>((game.A.col(k).array() != 0.0).count()));
    return most;
  }

  template <class Changed>
  void change(Index /*n*/, Index k, Count /*count*/, int delta, Changed&& changed) {
    const auto column = static_cast<std::size_t>(k);
    for (std::size_t e = start_[column]; e < start_[column + 1]; ++e) {
      const Index i = row_[e];
      if (delta > 0)
        p_[i] += step_[e];
      else
        p_[i] -= step_[e];
      changed(i);
    }
  }

 private:
  std::vector<std::size_t> start_;  // column k's entries: [start_[k], start_[k + 1])
  std::vector<Index> row_;
  std::vector<double> step_;  // A(row, k) / N
};

// p_i depends on the load of its resource only: O(1) per event with one population (resource
// i is strategy i), O(strategies sharing the resource) when populations share tasks.
class CongestionPayoffs : public PayoffsFromCounts<CongestionGame> {
 public:
  CongestionPayoffs(const CongestionGame& game, Count population)
      : PayoffsFromCounts(game, population),
        on_resource_(static_cast<std::size_t>(game.size())),
        resource_count_(game.size()) {
    for (Index i = 0; i < game.size(); ++i)
      on_resource_[static_cast<std::size_t>(game.resource_of(i))].push_back(i);
  }

  void reset(Index n, const Count* counts) {
    PayoffsFromCounts::reset(n, counts);
    resource_count_.setZero();
    for (Index i = 0; i < n; ++i) resource_count_[game_.resource_of(i)] += counts[i];
  }

  void change(Index n, Index k, Count count, int delta) {
    change(n, k, count, delta, [](Index) {});
  }
  // The same, returning a bound on the spread max_i dp_i - min_i dp_i of the payoff change
  // (RateBound). Only the payoffs on k's resource move; the others' change is 0 exactly, so 0
  // is in the range (a larger bound when every strategy shares the resource: still a bound).
  // The float differences are exact up to a relative eps (Sterbenz aside): 1e-12 covers them.
  double change_bounded(Index /*n*/, Index k, Count count, int delta) {
    double low = 0.0, high = 0.0;
    move_payoffs(k, count, delta, [&](Index i, double before) {
      low = std::min(low, p_[i] - before);
      high = std::max(high, p_[i] - before);
    });
    return (std::max(high, 0.0) - std::min(low, 0.0)) * (1.0 + 1e-12);
  }
  // The same, reporting each payoff that changed to `changed`.
  template <class Changed>
  void change(Index /*n*/, Index k, Count count, int delta, Changed&& changed) {
    move_payoffs(k, count, delta, [&](Index i, double /*before*/) { changed(i); });
  }

 private:
  // Recomputes the payoffs that k's count change moves (k's own, or those on its resource) and
  // reports each to moved(i, its payoff before).
  template <class Moved>
  void move_payoffs(Index k, Count count, int delta, Moved&& moved) {
    if (game_.resource.empty()) {
      const double before = p_[k];
      p_[k] = payoff(k, count);
      moved(k, before);
      return;
    }
    const Index r = game_.resource_of(k);
    resource_count_[r] += delta;
    for (Index i : on_resource_[static_cast<std::size_t>(r)]) {
      const double before = p_[i];
      p_[i] = payoff(i, resource_count_[r]);
      moved(i, before);
    }
  }
  double payoff(Index i, Count load_count) const {
    const double share = static_cast<double>(load_count) / population_;
    const double load = game_.exponent == 1.0 ? share : std::pow(share, game_.exponent);
    return -(game_.alpha[i] + game_.beta[i] * load);
  }

  std::vector<std::vector<Index>> on_resource_;  // the strategies of each resource
  CountVector resource_count_;                   // agents in the game on each resource
};

// A callable game (a Python function, say) has no incremental form: F is evaluated in full at
// every change of a count, i.e. twice per switch with a delay (departure and arrival) and per
// arrival; that call is the cost of an event.
class CallablePayoffs : public PayoffsFromCounts<CallableGame> {
 public:
  using PayoffsFromCounts::PayoffsFromCounts;

  void change(Index /*n*/, Index k, Count count, int /*delta*/) {
    shares_[k] = static_cast<double>(count) / population_;
    game_.payoff(shares_, p_);
  }
};

inline LinearPayoffs make_payoff_kernel(const LinearGame& game, Count population) {
  return {game, population};
}
inline CongestionPayoffs make_payoff_kernel(const CongestionGame& game, Count population) {
  return {game, population};
}
inline CallablePayoffs make_payoff_kernel(const CallableGame& game, Count population) {
  return {game, population};
}

}  // namespace popsim
