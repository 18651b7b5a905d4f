#include "popsim/agents/detail/staged_transit.hpp"

#include <algorithm>
#include <bit>

namespace popsim {

namespace {

double stage_rate(const TransitLaw& law, double mean) {
  return law.stages() / mean;
}

}  // namespace

bool StagedTransit::fits(const Delays& delays) {
  const TransitPairs pairs(delays);
  std::vector<double> rates;
  for (int q = 0; q < pairs.queues(); ++q) {
    const TransitLaw& law = delays.law_of(pairs.from(q), pairs.to(q));
    if (!law.is_chain() || law.stages() > kMaxStages) return false;
    const double rate = stage_rate(law, delays.d(pairs.from(q), pairs.to(q)));
    if (std::find(rates.begin(), rates.end(), rate) == rates.end()) rates.push_back(rate);
  }
  return !rates.empty() && rates.size() <= static_cast<std::size_t>(kMaxRates);
}

bool counted_stages_fit(const Problem& problem, const Delays& delays) {
  return StagedTransit::fits(delays) && !(flat_initial_arrival(problem).array() > 0.0).any();
}

StagedTransit::StagedTransit(const Delays& delays, Engine& rng)
    : TransitPairs(delays), residual_(exponential1(rng)), rng_(&rng) {
  for (int q = 0; q < queues(); ++q) {
    const TransitLaw& law = delays.law_of(from(q), to(q));
    assert(law.is_chain() && law.stages() <= kMaxStages);
    stages_.push_back(law.stages());
    const double rate = stage_rate(law, delays.d(from(q), to(q)));
    const auto known = std::find(class_rate_.begin(), class_rate_.end(), rate);
    class_of_.push_back(static_cast<int>(known - class_rate_.begin()));
    if (known == class_rate_.end()) class_rate_.push_back(rate);
  }
  // Slots by class: a class's agents are one run of slots, hence of the tree's prefix sums.
  slot_of_.assign(stages_.size(), 0);
  for (std::size_t c = 0; c < class_rate_.size(); ++c)
    for (std::size_t q = 0; q < stages_.size(); ++q)
      if (class_of_[q] == static_cast<int>(c)) {
        slot_of_[q] = queue_at_.size();
        queue_at_.push_back(static_cast<int>(q));
      }
  for (double rate : class_rate_) class_inverse_.push_back(1.0 / rate);
  count_.assign(stages_.size(), 0);
  class_count_.assign(class_rate_.size(), 0);
  stages_held_.assign(stages_.size() * kMaxStages, 0);
  const std::size_t padded = std::bit_ceil(std::max<std::size_t>(queue_at_.size(), 1));
  queue_at_.resize(padded, queue_at_.empty() ? 0 : queue_at_.back());  // never reached
  tree_.assign(padded + 1, 0);
  top_bit_ = padded / 2;
}

std::uint64_t StagedTransit::bytes_for(const Delays& delays) {
  const auto pairs = static_cast<std::size_t>(TransitPairs(delays).queues());
  return (std::bit_ceil(std::max<std::size_t>(pairs, 1)) + 1 + pairs * kMaxStages) * sizeof(Count);
}

void StagedTransit::joined(int queue, Count delta) {
  const auto q = static_cast<std::size_t>(queue);
  add(slot_of_[q], delta);
  count_[q] += delta;
  class_count_[static_cast<std::size_t>(class_of_[q])] += delta;
  total_ += delta;
  // S from the integer counts: no rounding accumulates.
  double rate = 0.0;
  for (std::size_t c = 0; c < class_rate_.size(); ++c)
    rate += static_cast<double>(class_count_[c]) * class_rate_[c];
  rate_ = rate;
  inverse_ = rate > 0.0 ? 1.0 / rate : 0.0;
  next_ = rate > 0.0 ? clock_ + residual_ * inverse_ : kInfinity;
}

void StagedTransit::start_in_transit(int queue, Count count) {
  const int k = stages_[static_cast<std::size_t>(queue)];
  Count* held = stage_count(queue);
  for (Count a = 0; a < count; ++a) ++held[std::min(k - 1, static_cast<int>(uniform01(*rng_) * k))];
  joined(queue, count);
}

std::size_t StagedTransit::pick_class(double u, double& below, Count& agents_before) const {
  // The number of classes whose cumulative weight u has passed, counted without branches; an
  // empty class adds no weight, so it is passed or not with the class before it.
  std::size_t chosen = 0;
  double cumulative = 0.0;
  Count agents = 0;
  below = 0.0;
  agents_before = 0;
  for (std::size_t c = 0; c + 1 < class_rate_.size(); ++c) {
    cumulative += static_cast<double>(class_count_[c]) * class_rate_[c];
    agents += class_count_[c];
    const bool past = u >= cumulative;
    chosen += past ? 1 : 0;
    below = past ? cumulative : below;
    agents_before = past ? agents : agents_before;
  }
  if (class_count_[chosen] > 0) return chosen;
  // Only rounding (u at the total) lands in an empty class: take the last non-empty one.
  while (class_count_[chosen] == 0) --chosen;
  below = 0.0;
  agents_before = 0;
  for (std::size_t c = 0; c < chosen; ++c) {
    below += static_cast<double>(class_count_[c]) * class_rate_[c];
    agents_before += class_count_[c];
  }
  return chosen;
}

int StagedTransit::complete_stage() {
  assert(total_ > 0 && next_ < kInfinity);
  clock_ = next_;
  double below = 0.0;
  Count agent = 0;
  const double u = uniform01(*rng_) * rate_;
  const std::size_t c = pick_class(u, below, agent);
  // Within the class every agent has the same rate: u's place in it picks one uniformly.
  agent += std::clamp<Count>(static_cast<Count>((u - below) * class_inverse_[c]), 0,
                             class_count_[c] - 1);
  // The slot holding agent number `agent`: the largest prefix of slots holding <= agent.
  std::size_t at = 0;
  for (std::size_t bit = top_bit_; bit > 0; bit >>= 1) {
    const Count held = tree_[at + bit];
    const bool past = held <= agent;
    at += past ? bit : 0;
    agent -= past ? held : 0;
  }
  const int queue = queue_at_[at];
  const int k = stages_[static_cast<std::size_t>(queue)];
  // Its stage: agent is now its place among the pair's agents, stage 1 first.
  Count* held = stage_count(queue);
  int stage = 0;
  Count cumulative = 0;
  for (int s = 0; s + 1 < k; ++s) {
    cumulative += held[s];
    stage += agent >= cumulative ? 1 : 0;
  }
  --held[stage];
  residual_ = exponential1(*rng_);
  if (stage + 1 < k) {  // on to the next stage: S is unchanged
    ++held[stage + 1];
    next_ = clock_ + residual_ * inverse_;
    ++stage_steps_;
    return kNoQueue;
  }
  joined(queue, -1);
  return queue;
}

void StagedTransit::in_transit_to(CountVector& out) const {
  sum_by_destination(out, [this](int q) { return size(q); });
}

}  // namespace popsim
