// The quantities reported at every output time of a path. One population: x_1..x_n, y_1..y_n,
// then the derived y (the share in transit), lambda, storage (Smith's S-bar with storage_rho,
// the quantity the step-down policy watches) and dist_ne (the distance to the nearest Nash
// equilibrium, NaN when none is known). Several populations, named p: x.<p>.<i> and y.<p>.<i>
// block by block, y.<p> (each population's share of all agents in transit), y, lambda.<p>,
// storage (the sum of the populations' S-bar, each with its protocol's storage_rho) and dist_ne
// (for classes sharing one game, of the aggregate state sum_p x^p to the game's equilibria;
// otherwise of the whole state to the multi-population game's equilibria).
#pragma once

#include <string>
#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

// What the derived quantities need besides the path itself.
struct QuantityContext {
  const Game& game;                            // on the flat state of all populations
  const Protocol& protocol;                    // of the first population
  const std::vector<Vector>& nash_equilibria;  // in the state dist_ne measures
  const Problem* problem = nullptr;            // set for several populations
};

// The rho of the storage function S-bar(x, p) = 1/2 sum_ij x_i rho [p_j - p_i]_+^2 that the
// outputs report and step-down watches: the protocol's for smith, 1 for the other protocols.
// S-bar is zero exactly where every strategy in use is a best response, so it measures
// disequilibrium whatever the protocol.
double storage_rho(const Protocol& protocol);

// The context of a problem's paths, holding what it refers to: the flat game and the equilibria
// (computed here).
class PathQuantities {
 public:
  explicit PathQuantities(const Problem& problem);
  QuantityContext context() const;
  const std::vector<Vector>& equilibria() const { return equilibria_; }

 private:
  Problem problem_;
  Game game_;
  std::vector<Vector> equilibria_;
};

// The equilibria dist_ne measures against: of the game (one population, or classes sharing it:
// aggregate states), or of the multi-population game (flat states, each population on the
// simplex scaled by its mass).
std::vector<Vector> problem_equilibria(const Problem& problem);

// The names of the quantities, for one population of n strategies or for the context's problem.
std::vector<std::string> trajectory_quantities(Index strategies);
std::vector<std::string> trajectory_quantities(const QuantityContext& context, Index strategies);

// Fills `out` with row r's quantities in the order of the names.
void trajectory_quantities_row(const Trajectory& path, Index r, const QuantityContext& context,
                               double* out);

// Euclidean distance from x to the nearest of `equilibria`; NaN when there are none.
double distance_to_nearest(const Vector& x, const std::vector<Vector>& equilibria);

// The in-game state dist_ne measures: x itself, or for classes sharing one game the aggregate
// sum_p x^p.
Vector measured_state(const Problem& problem, const Vector& x);

}  // namespace popsim
