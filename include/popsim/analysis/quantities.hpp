// The quantities reported at every output time of a path: x_1..x_n, y_1..y_n, then the derived
// y (the share in transit), lambda, storage (Smith's S-bar with storage_rho, the quantity the
// step-down policy watches) and dist_ne (the distance to the nearest Nash equilibrium, NaN when
// none is known).
#pragma once

#include <string>
#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

// What the derived quantities need besides the path itself.
struct QuantityContext {
  const Game& game;
  const Protocol& protocol;
  const std::vector<Vector>& nash_equilibria;
};

// The rho of the storage function S-bar(x, p) = 1/2 sum_ij x_i rho [p_j - p_i]_+^2 that the
// outputs report and step-down watches: the protocol's for smith, 1 for the other protocols.
// S-bar is zero exactly where every strategy in use is a best response, so it measures
// disequilibrium whatever the protocol.
double storage_rho(const Protocol& protocol);

// Their names: x1..xn, y1..yn, y, lambda, storage, dist_ne.
std::vector<std::string> trajectory_quantities(Index strategies);

// Fills `out` (size 2n + 4) with row r's quantities in the order above.
void trajectory_quantities_row(const Trajectory& path, Index r, const QuantityContext& context,
                               double* out);

// Euclidean distance from x to the nearest of `equilibria`; NaN when there are none.
double distance_to_nearest(const Vector& x, const std::vector<Vector>& equilibria);

}  // namespace popsim
