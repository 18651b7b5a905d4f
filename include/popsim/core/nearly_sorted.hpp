// Insertion sort of indices by their keys, for orders that change little from one call to the
// next (strategies by payoff, event after event): O(n) plus one move per inversion, and stable.
// Shared by the protocols' kernels (model) and the exact engine's rates in payoff order (agents).
#pragma once

#include <cstddef>
#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

// Keeps `order` sorted by ascending key[order[k]].
template <class Keys>
void sort_nearly_sorted(std::vector<Index>& order, const Keys& key) {
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Index moving = order[k];
    std::size_t m = k;
    while (m > 0 && key[order[m - 1]] > key[moving]) {
      order[m] = order[m - 1];
      --m;
    }
    order[m] = moving;
  }
}

}  // namespace popsim
