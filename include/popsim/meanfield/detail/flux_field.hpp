// The right-hand side of the mean field at one state: payoffs, switch probabilities and the
// rate-free departure flux q_ji = x_j rho_ji(F(x)) of every pair (phi = lambda q). Templated on
// the concrete game and protocol so that the solver's inner loop has no dispatch.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "popsim/core/error.hpp"
#include "popsim/core/types.hpp"
#include "popsim/meanfield/detail/transit_pairs.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

struct FluxEvaluation {
  Vector x;  // the state (input)
  Vector p;  // F(x)
  Matrix R;  // R(i, j) = probability i -> j
  Vector q;  // per pair, rate-free departure flux

  void resize(Index n, Index pairs) {
    x.resize(n);
    p.resize(n);
    R.resize(n, n);
    q.resize(pairs);
  }
  // The buffers change hands, nothing is copied (the solver swaps two evaluations every step).
  friend void swap(FluxEvaluation& a, FluxEvaluation& b) noexcept {
    a.x.swap(b.x);
    a.p.swap(b.p);
    a.R.swap(b.R);
    a.q.swap(b.q);
  }
};

// Size > 0: the number of strategies, fixed at compile time (see Kernel); -1: any.
template <class GameT, class ProtocolT, int Size = -1>
class FluxField {
 public:
  FluxField(const GameT& game, const ProtocolT& protocol, const TransitPairs& pairs)
      : game_(game), protocol_(protocol), pairs_(pairs) {}

  // Fills e.p, e.R, e.q from e.x; t only labels the error when F(x) is not finite.
  void evaluate(FluxEvaluation& e, Time t) const {
    payoff(e.x, e.p, t);
    if constexpr (requires { protocol_.pair_flux(0.0, e.p, Index{0}, Index{1}); }) {
      // Protocols whose rho_ij depends on p_i and p_j only (Smith, the paper's) give the flux
      // per pair: no n x n probability matrix in the loop.
      const TransitPair* pair = pairs_.data();
      const double* x = e.x.data();
      double* q = e.q.data();
      for (Index k = 0, pairs = pairs_.size(); k < pairs; ++k, ++pair)
        q[k] = protocol_.pair_flux(x[pair->from], e.p, pair->from, pair->to);
    } else {
      protocol_.switch_probabilities(e.x, e.p, e.R);
      for (Index k = 0; k < pairs_.size(); ++k) {
        const TransitPair& pair = pairs_[k];
        e.q[k] = e.x[pair.from] * e.R(pair.from, pair.to);
      }
    }
  }

  void payoff(const Vector& x, Vector& p, Time t) const {
    // One test for all entries: a NaN or an infinity anywhere makes the sum non-finite.
    double sum = 0.0;
    if constexpr (std::is_same_v<GameT, LinearGame>) {
      sum = linear_payoff(x.data(), p.data(), strategies(x));
    } else {
      game_.payoff(x, p);
      for (Index i = 0; i < p.size(); ++i) sum += p[i];
    }
    if (!std::isfinite(sum)) fail(x, t);
  }

  // dx/dt at e: pair k departs at rate[k] (its population's lambda), instant pairs arrive at
  // once, delayed pairs arrive at the given rates (already including the rate in force at their
  // departure).
  void derivative(const FluxEvaluation& e, const Vector& rate, const double* arrivals,
                  Vector& dx) const {
    const double* q = e.q.data();
    const double* r = rate.data();
    double* out = departures_.data();
    for (Index k = 0, pairs = pairs_.size(); k < pairs; ++k) out[k] = r[k] * q[k];
    pairs_.balance(nullptr, out, arrivals, dx.data());
  }

 private:
  static Index strategies(const Vector& x) {
    if constexpr (Size > 0)
      return Size;
    else
      return x.size();
  }

  // p = A x + c, each entry summed over k in increasing order and c added last: the order of
  // Eigen's coefficient-wise (lazy) product, whose results the outputs were made with, without
  // its run-time dispatch on the size (which costs more than the arithmetic at n = 3).
  // Returns the sum of the payoffs (for the finiteness test), from registers.
  double linear_payoff(const double* x, double* p, Index n) const {
    const double* a = game_.A.data();  // column-major
    const double* c = game_.c.data();
    double total = 0.0;
    for (Index i = 0; i < n; ++i) {
      double sum = a[i] * x[0];
      for (Index k = 1; k < n; ++k) sum += a[i + k * n] * x[k];
      p[i] = sum + c[i];
      total += sum + c[i];
    }
    return total;
  }

  [[noreturn, gnu::noinline]] static void fail(const Vector& x, Time t) {
    std::string state;
    for (Index i = 0; i < x.size(); ++i) state += fmt::format("{}{}", i ? ", " : "", x[i]);
    throw RuntimeFailure(
        fmt::format("the payoff map produced a non-finite value at t = {} for x = ({})", t, state));
  }

  const GameT& game_;
  const ProtocolT& protocol_;
  const TransitPairs& pairs_;
  mutable Vector departures_ = Vector::Zero(pairs_.size());  // derivative()'s per pair
};

}  // namespace popsim
