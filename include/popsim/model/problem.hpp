// A problem: everything that defines the model's solution, whichever engine computes it. The
// population game with its revision protocol and transit delays, the initial state, the rate
// policy and the output grid. Engines (meanfield/, agents/) take a Problem plus their own
// numerical settings; a scenario (scenario/) is a Problem plus names, engine settings and where
// each value came from. Build one in code, check it with check_problem (analysis/), run it.
#pragma once

#include "popsim/core/error.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

// Outputs at t = k * output_step, k = 0, 1, ... while k * output_step <= horizon.
struct TimeSpec {
  double horizon = 30.0;
  double output_step = 0.1;
};

struct Problem {
  Game game = Game::rps(1.0, 2.0);
  Protocol protocol{Smith{}};
  Delays delays = Delays::abs_diff(3, 1.0);
  Vector x0 = Vector::Constant(3, 1.0 / 3.0);  // in-game shares at t = 0, on the simplex
  RateSpec rate;
  TimeSpec time;

  Index strategies() const { return game.size(); }
};

// Everything about a problem that is cheap to check and that an engine needs in order not to
// fail: sizes, finiteness and ranges of the game, protocol parameters, delays, initial state,
// rate policy and time grid. Key paths as in scenario files ("delays.d[2][0]", "rate.gamma").
// The costly checks that need the analysis (admissible rho, Algorithm 1's constants) are in
// analysis/problem_check.hpp.
void check_problem_structure(const Problem& problem, Violations& out);

}  // namespace popsim
