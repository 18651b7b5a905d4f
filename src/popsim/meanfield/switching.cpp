#include "popsim/meanfield/detail/switching.hpp"

namespace popsim {

std::vector<SwitchingFunction> switching_functions(const Protocol& protocol, Index n) {
  return std::visit([n](const auto& m) { return m.switching_functions(n); }, protocol.model());
}

// Forbidden moves (and moves between populations) have no pair: index() gives -1 for them,
// and they carry no flux, so they are left out.
std::vector<Index> affected_pairs(const SwitchingFunction& f, const TransitPairs& pairs) {
  std::vector<Index> out;
  const auto add = [&](Index from, Index to) {
    const Index k = pairs.index(from, to);
    if (k >= 0) out.push_back(k);
  };
  if (f.down >= 0) {
    add(f.down, f.up);
    add(f.up, f.down);
    return out;
  }
  for (Index k = 0; k < pairs.strategies(); ++k)
    if (k != f.up) add(k, f.up);
  return out;
}

}  // namespace popsim
