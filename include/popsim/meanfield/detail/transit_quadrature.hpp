// The mean field's convolution of a departure flux with a transit-time density, for the laws
// that are not a chain of exponential stages: arrivals into i from j at t are
//   sum_m w_m phi_ji(t - u_m),
// a quadrature over cells of the law's support: two Gauss nodes per cell with respect to the
// density itself (exact for a cubic flux within the cell, whatever the density's shape), the
// weights the cell's exact probability. Cells are max(2h, h u / mean) wide (h the solver's
// step). Measured second order in h (tests/meanfield/random_delays_test.cpp): each node's
// arrivals switch on with a jump when the first departures reach its lag, and no step lands on
// those. An unbounded law is cut at its
// 1 - kTransitTail quantile and the mass beyond is delivered at the cut; the weights sum to 1 to
// rounding, so every departed mass arrives once (mass stays exact). Lags shorter than one step
// count as one step (the solver's steps never exceed the shortest lag).
#pragma once

#include <vector>

#include "popsim/model/transit_law.hpp"

namespace popsim::meanfield_detail {

inline constexpr double kTransitTail = 1e-9;

struct QuadratureNode {
  double lag;
  double weight;
};

// The nodes for a law of mean `mean` > 0 and a solver step `step` > 0, by increasing lag.
std::vector<QuadratureNode> transit_quadrature(const TransitLaw& law, double mean, double step);

// Where the quadrature cuts the law: its 1 - kTransitTail quantile, or its support's end.
double transit_cut(const TransitLaw& law, double mean);

}  // namespace popsim::meanfield_detail
