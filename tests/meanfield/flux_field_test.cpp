#include "popsim/meanfield/detail/flux_field.hpp"

#include <gtest/gtest.h>

#include "popsim/meanfield/detail/transit_pairs.hpp"

namespace popsim {
namespace {

// The written-out Smith fluxes equal x_j times the protocol's own switch probabilities, and the
// derivative moves departures out of j and (instant pairs) into i.
TEST(FluxField, SmithFluxesMatchTheProtocolsProbabilities) {
  const Game game = Game::rps(1.0, 2.0);
  const auto& linear = std::get<LinearGame>(game.model());
  Delays delays = Delays::abs_diff(3, 1.0);
  delays.d(2, 1) = 0.0;  // one instant switch
  const TransitPairs pairs(delays);
  const Smith smith{0.25};
  const FluxField<LinearGame, Smith> field(linear, smith, pairs);
  FluxEvaluation e;
  e.resize(3, pairs.size());
  e.x << 0.5, 0.2, 0.25;  // in game: 0.95
  field.evaluate(e, 0.0);
  const Matrix R = Protocol{smith}.switch_probabilities(e.x, game.payoff(e.x));
  Vector expected_dx = Vector::Zero(3);
  const Vector arrivals = Vector::Constant(pairs.delayed(), 0.01);
  for (Index k = 0; k < pairs.size(); ++k) {
    const TransitPair& pair = pairs[k];
    EXPECT_DOUBLE_EQ(e.q[k], e.x[pair.from] * R(pair.from, pair.to));
    expected_dx[pair.from] -= 2.0 * e.q[k];
    expected_dx[pair.to] += k < pairs.delayed() ? 0.01 : 2.0 * e.q[k];
  }
  Vector dx(3);
  field.derivative(e, Vector::Constant(pairs.size(), 2.0), arrivals.data(), dx);
  EXPECT_LT((dx - expected_dx).cwiseAbs().maxCoeff(), 1e-16);
}

}  // namespace
}  // namespace popsim
