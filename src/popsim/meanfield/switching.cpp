#include "popsim/meanfield/detail/switching.hpp"

namespace popsim {

std::vector<SwitchingFunction> switching_functions(const Protocol& protocol, Index n) {
  std::vector<SwitchingFunction> out;
  if (std::holds_alternative<Logit>(protocol.model())) return out;
  if (std::holds_alternative<Bnn>(protocol.model())) {
    for (Index j = 0; j < n; ++j) out.push_back({j, -1});
    return out;
  }
  // Smith and pairwise: [p_j - p_i]_+ for every unordered pair.
  for (Index i = 0; i < n; ++i)
    for (Index j = i + 1; j < n; ++j) out.push_back({j, i});
  return out;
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
