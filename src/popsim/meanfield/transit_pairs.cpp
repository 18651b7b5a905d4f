#include <algorithm>
#include <limits>
#include <stdexcept>

#include "popsim/meanfield/detail/transit_pairs.hpp"
#include "popsim/meanfield/detail/transit_quadrature.hpp"

namespace popsim {
namespace {

enum class Handling { kInstant, kFixed, kQuadrature, kChain };

Handling handling(const Delays& delays, Index j, Index i, const TransitPlan& plan) {
  if (!(delays.d(j, i) > 0.0)) return Handling::kInstant;
  const TransitLaw& law = delays.law_of(j, i);
  if (law.is_fixed()) return Handling::kFixed;
  if (!(plan.step > 0.0))
    throw std::logic_error("TransitPairs: random transit laws need the solver's step");
  return law.is_chain() && plan.chain_trick ? Handling::kChain : Handling::kQuadrature;
}

}  // namespace

TransitPairs::TransitPairs(const Delays& delays, const TransitPlan& plan)
    : n_(delays.size()), index_(static_cast<std::size_t>(n_ * n_), -1) {
  const auto each_allowed = [&](Handling kind, auto&& f) {
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i)
        if (i != j && delays.allowed(j, i) && handling(delays, j, i, plan) == kind) f(j, i);
  };
  each_allowed(Handling::kFixed, [&](Index j, Index i) { group_delay_.push_back(delays.d(j, i)); });
  std::sort(group_delay_.begin(), group_delay_.end());
  group_delay_.erase(std::unique(group_delay_.begin(), group_delay_.end()), group_delay_.end());

  // Fixed pairs group by group (exact equality of delays: a group shares its lookups), then the
  // quadrature pairs, the chains and the instant pairs.
  group_begin_.push_back(0);
  for (Index g = 0; g < groups(); ++g) {
    each_allowed(Handling::kFixed, [&](Index j, Index i) {
      if (delays.d(j, i) == group_delay(g)) pairs_.push_back({j, i, group_delay(g), g});
    });
    group_begin_.push_back(size());
  }
  each_allowed(Handling::kQuadrature, [&](Index j, Index i) {
    for (const auto& node :
         meanfield_detail::transit_quadrature(delays.law_of(j, i), delays.d(j, i), plan.step))
      readers_.push_back({size(), node.lag, node.weight});
    pairs_.push_back({j, i, delays.d(j, i), -1});
  });
  in_history_ = size();
  each_allowed(Handling::kChain, [&](Index j, Index i) {
    const int stages = delays.law_of(j, i).stages();
    chains_.push_back({size(), stages, stages / delays.d(j, i), chain_stages_});
    chain_stages_ += stages;
    pairs_.push_back({j, i, delays.d(j, i), -1});
  });
  delayed_ = size();
  each_allowed(Handling::kInstant, [&](Index j, Index i) { pairs_.push_back({j, i, 0.0, -1}); });
  for (Index k = 0; k < size(); ++k)
    index_[static_cast<std::size_t>(pairs_[k].from * n_ + pairs_[k].to)] = k;
  ends_begin_.push_back(0);
  for (Index i = 0; i < n_; ++i) {
    for (Index k = 0; k < size(); ++k) {
      if (pairs_[k].from == i) ends_.push_back(2 * k);
      if (pairs_[k].to == i) ends_.push_back(2 * k + 1);
    }
    ends_begin_.push_back(static_cast<Index>(ends_.size()));
  }
}

Index TransitPairs::index(Index from, Index to) const {
  return index_[static_cast<std::size_t>(from * n_ + to)];
}

double TransitPairs::min_delay() const {
  return group_delay_.empty() ? std::numeric_limits<double>::infinity() : group_delay_.front();
}

double TransitPairs::max_step() const {
  double step = min_delay();
  for (const TransitReader& r : readers_) step = std::min(step, r.lag);
  for (const TransitChain& c : chains_) step = std::min(step, 1.0 / c.rate);
  return step;
}

double TransitPairs::longest_lag() const {
  double lag = group_delay_.empty() ? 0.0 : group_delay_.back();
  for (const TransitReader& r : readers_) lag = std::max(lag, r.lag);
  return lag;
}

}  // namespace popsim
