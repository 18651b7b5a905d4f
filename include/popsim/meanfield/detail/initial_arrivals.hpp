// The mean field's agents in transit at t = 0 (initial.y): pair j -> i holds y_i shared equally
// by the pairs into i with a transit (transit_origins), and delivers it with the renewal
// residual of the pair's law as the solver discretises it (model/transit_residual.hpp). For the
// pairs in the history (a fixed delay: one node (d, 1); a quadrature pair: its nodes
// (u_m, w_m)) the residual's distribution function is
//   G(t) = sum_m w_m min(t, u_m) / sum_m w_m u_m,
// uniform on (0, d] for a fixed delay; it reaches exactly 1 at the longest lag, so every bit
// arrives once. A chain (exponential, Erlang) starts with its stages equally full, the exact
// residual of a chain of equal stages.
//
// With arrival times (initial.y_arrival) a strategy's travellers are instead a point mass: each
// pair into it holds its share until that time and delivers all of it then (points()). The
// solver ends a step on the time and moves the mass into the game after accepting that step, so
// x jumps exactly there and no step's dense output straddles the jump (kernel_impl.hpp).
#pragma once

#include <utility>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/meanfield/detail/transit_pairs.hpp"

namespace popsim::meanfield_detail {

class InitialArrivals {
 public:
  // A pair's travellers that all arrive at one time.
  struct Point {
    Index pair;
    Time time;
    double mass;
  };

  // y_to: the flat shares in transit to each strategy at t = 0 (zeros: nobody); arrival_to:
  // their arrival times (0 or empty: the renewal residual).
  InitialArrivals(const TransitPairs& pairs, const Vector& y_to,
                  const Vector& arrival_to = Vector());

  bool empty() const { return pieces_.empty() && stages_.empty() && points_.empty(); }
  // The point masses, in increasing time.
  const std::vector<Point>& points() const { return points_; }
  // Each delayed pair's transit at t = 0, into y (size pairs.delayed()).
  void transit(Vector& y) const;
  // The chains' stages at t = 0, into z (size pairs.chain_stages()).
  void stages(Vector& z) const;
  // Adds the history pairs' arrival rates at t (the left limit when `left`) to r.
  void add_rates(Time t, bool left, double* r) const;
  // Adds the mass the history pairs deliver over [t0, t1] to out.
  void add_delivered(Time t0, Time t1, double* out) const;

 private:
  struct Node {
    double lag, weight;
  };
  struct Piece {
    Index pair;
    double mass;
    double mean;  // sum_m w_m u_m
    double last;  // the longest lag: nothing arrives after it
    std::vector<Node> nodes;
  };
  double cumulative(const Piece& piece, Time t) const;

  std::vector<Piece> pieces_;
  std::vector<Point> points_;
  std::vector<double> transit_;                   // per delayed pair
  std::vector<std::pair<Index, double>> stages_;  // (first stage, mass per stage) per chain
  std::vector<int> chain_stage_count_;
};

}  // namespace popsim::meanfield_detail
