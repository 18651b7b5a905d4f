#include "popsim/agents/detail/delay_queues.hpp"

#include <map>

namespace popsim {
namespace {

// Each transit queue's FIFO: one per distinct delay, numbered in order of first appearance.
std::vector<int> groups_by_delay(const TransitPairs& pairs, const Delays& delays,
                                 std::vector<double>& group_delay) {
  std::map<double, int> group_of_delay;
  std::vector<int> group_of;
  for (int q = 0; q < pairs.queues(); ++q) {
    const double d = delays.d(pairs.from(q), pairs.to(q));
    const auto [at, added] = group_of_delay.emplace(d, static_cast<int>(group_delay.size()));
    if (added) group_delay.push_back(d);
    group_of.push_back(at->second);
  }
  return group_of;
}

}  // namespace

DelayQueues::DelayQueues(const Delays& delays)
    : TransitPairs(delays),
      group_of_(groups_by_delay(*this, delays, group_delay_)),
      groups_(group_delay_.size()),
      initial_slot_(static_cast<int>(group_delay_.size())),
      earliest_(static_cast<int>(group_delay_.size()) + 1),
      to_count_(CountVector::Zero(delays.size())) {
  for (int q = 0; q < queues(); ++q) delay_.push_back(delays.d(from(q), to(q)));
}

int DelayQueues::delay_groups(const Delays& delays) {
  std::vector<double> group_delay;
  groups_by_delay(TransitPairs(delays), delays, group_delay);
  return static_cast<int>(group_delay.size());
}

void DelayQueues::arrive_at(int queue, double arrival) {
  if (!initial_) initial_ = std::make_unique<Initial>(queues());
  Initial& initial = *initial_;
  ArrivalQueue& fifo = initial.fifos[static_cast<std::size_t>(queue)];
  assert(fifo.empty() || arrival >= fifo.back_time());
  if (fifo.push(arrival, queue, pool_)) {  // a new front of this queue: maybe of all of them
    const double before = initial.front.time();
    const int before_queue = initial.front.key();
    initial.front.insert(queue, arrival, queue);
    if (!(before < kNever))
      earliest_.insert(initial_slot_, arrival, queue);
    else if (initial.front.key() != before_queue || initial.front.time() != before)
      earliest_.advance_earlier(initial_slot_, initial.front.time(), initial.front.key());
  }
  ++total_;
  ++to_count_[to(queue)];
}

int DelayQueues::arrive_initial() {
  Initial& initial = *initial_;
  const int queue = initial.front.key();
  ArrivalQueue& fifo = initial.fifos[static_cast<std::size_t>(queue)];
  fifo.pop_front(pool_);
  initial.front.advance_top(fifo.empty() ? kNever : fifo.front_time(), queue);
  earliest_.advance_top(initial.front.time(), initial.front.key());
  --total_;
  --to_count_[to(queue)];
  if (!(initial.front.time() < kNever)) initial_.reset();  // all arrived: its FIFOs go
  return queue;
}

}  // namespace popsim
