// The revision protocols of several populations acting on one flat state: population p's
// protocol on its own block of strategies (with the shares and payoffs of that block), nothing
// across blocks. The engines use it where one protocol would act on the whole state.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/population.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

class BlockProtocols {
 public:
  BlockProtocols(Layout layout, std::vector<Protocol> protocols);

  // n x n, block diagonal: out(i, j) = rho_ij of the population of i when j is in its block.
  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const;
  // Every block's switching functions in flat indices, with the block of their average payoff.
  std::vector<SwitchingFunction> switching_functions() const;

  const Layout& layout() const { return layout_; }
  const Protocol& protocol(int population) const {
    return protocols_[static_cast<std::size_t>(population)];
  }

 private:
  Layout layout_;
  std::vector<Protocol> protocols_;
  // Scratch for one block: the engines own their copy, so this is never shared between threads.
  mutable Vector x_, p_;
  mutable Matrix block_;
};

}  // namespace popsim
