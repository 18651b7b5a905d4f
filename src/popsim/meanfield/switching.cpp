#include "popsim/meanfield/detail/switching.hpp"

namespace popsim {

std::vector<SwitchingFunction> switching_functions(const Protocol& protocol, Index n) {
  return std::visit([n](const auto& m) { return m.switching_functions(n); }, protocol.model());
}

std::vector<Index> affected_pairs(const SwitchingFunction& f, const TransitPairs& pairs) {
  std::vector<Index> out;
  if (f.down >= 0) {
    out.push_back(pairs.index(f.down, f.up));
    out.push_back(pairs.index(f.up, f.down));
    return out;
  }
  for (Index k = 0; k < pairs.strategies(); ++k)
    if (k != f.up) out.push_back(pairs.index(k, f.up));
  return out;
}

}  // namespace popsim
