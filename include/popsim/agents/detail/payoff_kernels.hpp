// Payoffs p = F(c / N) kept current while counts change one agent at a time, so that an event
// costs O(n) (linear games: one column of A) or O(1) (congestion games: p_i depends on x_i
// only) instead of a full evaluation. reset() recomputes from the counts exactly as
// Game::payoff does, which the simulator calls at every output and control time so that
// rounding never accumulates.
#pragma once

#include <cmath>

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
      : PayoffsFromCounts(game, population), column_step_(game.A / population_) {}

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

 private:
  Matrix column_step_;  // A / N: the payoff change when one agent joins strategy k
};

class CongestionPayoffs : public PayoffsFromCounts<CongestionGame> {
 public:
  using PayoffsFromCounts::PayoffsFromCounts;

  void change(Index /*n*/, Index k, Count count, int /*delta*/) {
    const double share = static_cast<double>(count) / population_;
    const double load = game_.exponent == 1.0 ? share : std::pow(share, game_.exponent);
    p_[k] = -(game_.alpha[k] + game_.beta[k] * load);
  }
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
