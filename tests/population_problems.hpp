// Problems of several populations built in code, shared by the tests of the model, the mean
// field and the agents.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include "popsim/model/problem.hpp"

namespace popsim::testing {

inline Vector values(std::initializer_list<double> v) {
  Vector out(static_cast<Index>(v.size()));
  Index k = 0;
  for (double e : v) out[k++] = e;
  return out;
}

// A population of a block game: `strategies` of its own, uniform delays.
inline Population block_population(std::string name, double mass, Protocol protocol, double delay,
                                   Vector x0, RateSpec rate) {
  Population p;
  p.name = std::move(name);
  p.strategies = x0.size();
  p.mass = mass;
  p.protocol = std::move(protocol);
  p.delays = Delays::uniform(p.strategies, delay);
  p.x0 = std::move(x0);
  p.rate = std::move(rate);
  return p;
}

// Matching pennies between drivers (mass 0.6, strategies 1-2) and a fleet (0.4, strategies
// 3-4) as one 4 x 4 block matrix: the drivers gain what the fleet loses.
inline Problem bimatrix(Population drivers, Population fleet, double horizon) {
  Problem problem;
  Matrix A(4, 4);
  A << 0, 0, 1, -1, 0, 0, -1, 1, -1, 1, 0, 0, 1, -1, 0, 0;
  problem.game = Game::matrix(A, Vector::Zero(4));
  problem.coupling = Coupling::kBlocks;
  problem.populations = {std::move(drivers), std::move(fleet)};
  problem.time = {horizon, 0.1};
  return problem;
}

// A one-population problem split into two identical classes of masses 0.3 and 0.7 sharing its
// game.
inline Problem split_in_two(const Problem& one) {
  Problem two = one;
  two.coupling = Coupling::kShared;
  two.populations = {one.populations[0], one.populations[0]};
  two.populations[0].name = "a";
  two.populations[0].mass = 0.3;
  two.populations[1].name = "b";
  two.populations[1].mass = 0.7;
  return two;
}

}  // namespace popsim::testing
