// trajectory.csv: header t,x1..xn,y1..yn,y,lambda,storage,dist_ne; numbers in shortest
// round-trip form. storage is empty unless the protocol is Smith; dist_ne is empty when no
// Nash equilibrium is known.
#pragma once

#include <string>
#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

// What the derived columns need besides the path itself.
struct QuantityContext {
  const Game& game;
  const Protocol& protocol;
  const std::vector<Vector>& nash_equilibria;
};

// Column names after t: x1..xn, y1..yn, y, lambda, storage, dist_ne.
std::vector<std::string> trajectory_quantities(Index strategies);

// Fills `out` (size 2n + 4) with row r's quantities in the order above; storage and dist_ne
// are NaN where they are not defined (written as empty fields).
void trajectory_quantities_row(const Trajectory& path, Index r, const QuantityContext& context,
                               double* out);

// Euclidean distance from x to the nearest of `equilibria`; NaN when there are none.
double distance_to_nearest(const Vector& x, const std::vector<Vector>& equilibria);

std::string trajectory_csv(const Trajectory& path, const QuantityContext& context);

// Shortest round-trip decimal form; NaN as an empty field.
std::string format_number(double value);

}  // namespace popsim
