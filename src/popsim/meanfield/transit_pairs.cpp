#include <algorithm>
#include <limits>

#include "popsim/meanfield/detail/transit_pairs.hpp"

namespace popsim {

TransitPairs::TransitPairs(const Delays& delays)
    : n_(delays.size()), index_(static_cast<std::size_t>(n_ * n_), -1) {
  for (Index j = 0; j < n_; ++j)
    for (Index i = 0; i < n_; ++i)
      if (i != j && delays.allowed(j, i) && delays.d(j, i) > 0.0)
        group_delay_.push_back(delays.d(j, i));
  std::sort(group_delay_.begin(), group_delay_.end());
  group_delay_.erase(std::unique(group_delay_.begin(), group_delay_.end()), group_delay_.end());

  // Delayed pairs group by group (exact equality of delays: a group shares its lookups), then
  // the instant pairs.
  group_begin_.push_back(0);
  for (Index g = 0; g < groups(); ++g) {
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i)
        if (i != j && delays.allowed(j, i) && delays.d(j, i) == group_delay(g))
          pairs_.push_back({j, i, group_delay(g), g});
    group_begin_.push_back(size());
  }
  for (Index j = 0; j < n_; ++j)
    for (Index i = 0; i < n_; ++i)
      if (i != j && delays.allowed(j, i) && !(delays.d(j, i) > 0.0))
        pairs_.push_back({j, i, 0.0, -1});
  for (Index k = 0; k < size(); ++k)
    index_[static_cast<std::size_t>(pairs_[k].from * n_ + pairs_[k].to)] = k;
}

Index TransitPairs::index(Index from, Index to) const {
  return index_[static_cast<std::size_t>(from * n_ + to)];
}

double TransitPairs::min_delay() const {
  return group_delay_.empty() ? std::numeric_limits<double>::infinity() : group_delay_.front();
}

}  // namespace popsim
