// Populations: the agents of a problem come in P populations (Sandholm's multi-population
// games). Population p has a mass m_p (its share of all agents), its own n_p strategies, its own
// revision protocol, transit delays and revision rate with its own rate policy. It revises only
// within its own strategies, and its protocol sees the shares among its own agents in the game.
// The game's payoffs may depend on every population's state (model/game.hpp: the populations'
// strategies are consecutive blocks of the game's). One population of mass 1 is the model of
// the paper.
#pragma once

#include <string>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

struct Population {
  std::string name;      // labels its output columns (x.<name>.<i>) when there are several
  Index strategies = 0;  // 0: the game's (one population, or populations sharing the game)
  double mass = 1.0;     // its share of all agents; the masses sum to 1
  Protocol protocol{Smith{}};
  Delays delays = Delays::abs_diff(3, 1.0);    // among its own strategies
  Vector x0 = Vector::Constant(3, 1.0 / 3.0);  // shares of its agents in the game at t = 0
  // Shares of its agents in transit to each strategy at t = 0 (empty: nobody); x0 + y0 sums to
  // 1. They share the moves into a strategy equally (transit_origins) and have the renewal
  // residual of their trip left (model/transit_residual.hpp).
  Vector y0;
  // When given (n entries, one per strategy): the time at which the agents in transit to each
  // strategy arrive, all of them at once, instead of the renewal residual. An entry with
  // y0_i > 0 lies in (0, the longest reach into i]; those agents travel on the moves into i
  // that reach that far (arrival_origins). Empty: the renewal residual.
  Vector y_arrival;
  RateSpec rate;       // its own rate policy
  double kappa = 1.0;  // when one policy sets a shared rate lambda: it revises at kappa lambda
};

// Where each population's strategies sit among the game's: consecutive blocks in population
// order.
struct Block {
  Index offset = 0;
  Index size = 0;
};

class Layout {
 public:
  // The populations' numbers of strategies, in order.
  explicit Layout(const std::vector<Index>& sizes);

  int populations() const { return static_cast<int>(blocks_.size()); }
  Index strategies() const { return strategies_; }
  const Block& block(int population) const { return blocks_[static_cast<std::size_t>(population)]; }
  int population_of(Index strategy) const { return owner_[static_cast<std::size_t>(strategy)]; }

 private:
  std::vector<Block> blocks_;
  std::vector<int> owner_;
  Index strategies_ = 0;
};

}  // namespace popsim
