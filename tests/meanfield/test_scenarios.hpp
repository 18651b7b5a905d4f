// Scenarios and comparisons shared by the mean-field tests, built in code (the paper's game is
// in tests/paper_scenarios.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "../paper_scenarios.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::testing {

// A 4-strategy matrix game with delays that are not multiples of any step; the same numbers as
// tools/scenarios/examples/four_strategy_nongrid.toml. rho = 0.15 is admissible: the largest
// row sum of [p_j - p_i]_+ over the vertices of X_ext is 5.5 (column 3), and 0.15 * 5.5 < 1.
inline Scenario four_strategy_nongrid(double horizon = 100.0) {
  Scenario s;
  s.name = "four_strategy_nongrid";
  s.source = "test";
  Matrix A(4, 4);
  A << 0.0, -1.0, 0.5, 2.0,  //
      2.0, 0.0, -1.0, 0.3,   //
      0.2, 2.0, 0.0, -1.0,   //
      -1.0, 0.4, 2.0, 0.0;
  s.game = Game::matrix(A, Vector::Zero(4));
  s.populations[0].protocol = Protocol{Smith{0.15}};
  Matrix d(4, 4);
  d << 0.0, 0.737, 1.291, 0.4531,   //
      0.8123, 0.0, 0.6667, 1.05,    //
      1.3333, 0.5257, 0.0, 0.9091,  //
      0.3819, 1.1414, 0.7071, 0.0;
  s.populations[0].delays = Delays::matrix(d);
  s.populations[0].x0 = Vector(4);
  s.populations[0].x0 << 0.4, 0.3, 0.2, 0.1;
  s.time.horizon = horizon;
  s.time.output_step = 0.1;
  return s;
}

// A 4-site congestion game with travel times off every step grid; site 3 is empty at the
// equilibrium, so the flows into it stop and their running sums end at rounding level (they
// reached -2.2e-21 before shares in transit were clamped at output).
inline Scenario four_sites(const Protocol& protocol, double horizon = 200.0) {
  Scenario s;
  s.name = "four_sites";
  s.source = "test";
  s.game = Game::congestion((Vector(4) << 1.0, 1.5, 2.0, 0.5).finished(),
                            (Vector(4) << 2.0, 1.0, 3.0, 4.0).finished(), 1.0);
  s.populations[0].protocol = protocol;
  Matrix d(4, 4);
  d << 0.0, 0.7, 1.3, 2.1,  //
      0.7, 0.0, 0.9, 1.7,   //
      1.3, 0.9, 0.0, 0.45,  //
      2.1, 1.7, 0.45, 0.0;
  s.populations[0].delays = Delays::matrix(d);
  s.populations[0].x0 = (Vector(4) << 0.7, 0.1, 0.1, 0.1).finished();
  s.time.horizon = horizon;
  s.time.output_step = 0.5;
  return s;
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
