// Scenarios and comparisons shared by the mean-field tests, built in code (the paper's game is
// in tests/paper_scenarios.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "../paper_scenarios.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::testing {

// A one-population scenario built in code: its game, protocol, delays and start, on the output
// grid `output_step`.
inline Scenario in_code(std::string name, Game game, Protocol protocol, Matrix delays, Vector x0,
                        double horizon, double output_step) {
  Scenario s;
  s.name = std::move(name);
  s.source = "test";
  s.game = std::move(game);
  s.populations[0].protocol = std::move(protocol);
  s.populations[0].delays = Delays::matrix(std::move(delays));
  s.populations[0].x0 = std::move(x0);
  s.time.horizon = horizon;
  s.time.output_step = output_step;
  return s;
}

// A 4-strategy matrix game with delays that are not multiples of any step; the same numbers as
// tools/scenarios/examples/four_strategy_nongrid.toml. rho = 0.15 is admissible: the largest
// row sum of [p_j - p_i]_+ over the vertices of X_ext is 5.5 (column 3), and 0.15 * 5.5 < 1.
inline Scenario four_strategy_nongrid(double horizon = 100.0) {
  Matrix A(4, 4);
  A << 0.0, -1.0, 0.5, 2.0,  //
      2.0, 0.0, -1.0, 0.3,   //
      0.2, 2.0, 0.0, -1.0,   //
      -1.0, 0.4, 2.0, 0.0;
  Matrix d(4, 4);
  d << 0.0, 0.737, 1.291, 0.4531,   //
      0.8123, 0.0, 0.6667, 1.05,    //
      1.3333, 0.5257, 0.0, 0.9091,  //
      0.3819, 1.1414, 0.7071, 0.0;
  return in_code("four_strategy_nongrid", Game::matrix(A, Vector::Zero(4)), Protocol{Smith{0.15}},
                 d, (Vector(4) << 0.4, 0.3, 0.2, 0.1).finished(), horizon, 0.1);
}

// A 4-site congestion game with travel times off every step grid; site 3 is empty at the
// equilibrium, so the flows into it stop and their running sums end at rounding level (they
// reached -2.2e-21 before shares in transit were clamped at output).
inline Scenario four_sites(const Protocol& protocol, double horizon = 200.0) {
  Matrix d(4, 4);
  d << 0.0, 0.7, 1.3, 2.1,  //
      0.7, 0.0, 0.9, 1.7,   //
      1.3, 0.9, 0.0, 0.45,  //
      2.1, 1.7, 0.45, 0.0;
  return in_code("four_sites",
                 Game::congestion((Vector(4) << 1.0, 1.5, 2.0, 0.5).finished(),
                                  (Vector(4) << 2.0, 1.0, 3.0, 4.0).finished(), 1.0),
                 protocol, d, (Vector(4) << 0.7, 0.1, 0.1, 0.1).finished(), horizon, 0.5);
}

inline MeanfieldResult solve_with_step(const Scenario& s, double step) {
  MeanfieldOptions options = meanfield_options(s, s.meanfield);
  options.step = step;
  return solve_meanfield(s, options);
}

// Largest difference in any x_i or y_i over the rows both paths share (same output grid).
inline double max_difference(const Trajectory& a, const Trajectory& b) {
  double worst = 0.0;
  const Index rows = std::min(a.rows(), b.rows());
  for (Index r = 0; r < rows; ++r) {
    worst = std::max(worst, (a.x(r) - b.x(r)).cwiseAbs().maxCoeff());
    worst = std::max(worst, (a.y(r) - b.y(r)).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace popsim::testing
