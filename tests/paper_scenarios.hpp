// The paper's game as scenarios built in code, shared by the tests and the benchmarks.
#pragma once

#include <cstddef>
#include <string>

#include "popsim/scenario/run.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::testing {

// Fig. 1: rps a = 1, b = 2, Smith rho = 1/4, d_ji = |i - j|, x0 = (0.6, 0.3, 0.1), lambda = 1.
inline Scenario paper_fig1(Count population, double horizon = 30.0) {
  Scenario s;
  s.name = "fig1";
  s.source = "test";
  s.game = Game::rps(1.0, 2.0);
  s.populations[0].protocol = Protocol{Smith{0.25}};
  s.populations[0].delays = Delays::abs_diff(3, 1.0);
  s.populations[0].x0 = (Vector(3) << 0.6, 0.3, 0.1).finished();
  s.time.horizon = horizon;
  s.time.output_step = 0.1;
  s.agents.N = population;
  s.agents.control_step = 0.01;
  return s;
}

// Fig. 1 and 2: the same with a fixed rate lambda (the paper's fig. 2 has lambda = 1/2).
inline Scenario paper_scenario(double lambda, double horizon = 30.0) {
  Scenario s = paper_fig1(100000, horizon);
  s.populations[0].rate = FixedRateSpec{lambda};
  return s;
}

// Fig. 3: the same game with the rate tuned by Algorithm 1 (lambda0 = 1, delta = 0.25).
inline Scenario paper_fig3(Count population = 100000, double horizon = 30.0) {
  Scenario s = paper_fig1(population, horizon);
  s.name = "fig3";
  s.populations[0].rate = Algorithm1Spec{.lambda = 1.0, .delta = 0.25};
  return s;
}

// `classes` classes of s's one population, of equal mass, sharing its game (named class1,
// class2, ...): with two classes of three strategies, the exact simulator's engine of six.
inline Scenario classes_sharing(const Scenario& s, int classes) {
  Scenario out = s;
  out.coupling = Coupling::kShared;
  Population one = s.populations.front();
  one.mass = 1.0 / classes;
  out.populations.assign(static_cast<std::size_t>(classes), one);
  for (int p = 0; p < classes; ++p)
    out.populations[static_cast<std::size_t>(p)].name = "class" + std::to_string(p + 1);
  return out;
}

}  // namespace popsim::testing
