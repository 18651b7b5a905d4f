#include "popsim/agents/detail/arrival_calendar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace popsim {

namespace {

// How many slots ahead prefetch_ahead starts on a list (4 measured faster than 8 on fig1 at
// N = 10^6 with Erlang and lognormal trips, bench/RESULTS.md).
constexpr std::size_t kAhead = 4;

}  // namespace

ArrivalCalendar::ArrivalCalendar(double width) : inverse_width_(1.0 / width) {
  assert(width > 0.0 && std::isfinite(width));
  heads_.assign(nb_, kNone);
}

int ArrivalCalendar::allocate(double time, int queue) {
  assert(time >= 0.0 && queue >= 0);
  if (free_ != kNone) {
    const int node = free_;
    Node& n = nodes_[static_cast<std::size_t>(node)];
    free_ = n.next;
    n = {time, queue, kNone};
    return node;
  }
  if (nodes_.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("arrival calendar: more than 2^31 - 1 agents in transit");
  nodes_.push_back({time, queue, kNone});
  return static_cast<int>(nodes_.size() - 1);
}

void ArrivalCalendar::place(int node) {
  Node& n = nodes_[static_cast<std::size_t>(node)];
  const std::int64_t bucket = bucket_of(n.time);
  if (bucket <= cur_) {
    current_.push_back(node);
  } else if (static_cast<std::uint64_t>(bucket - cur_) < nb_) {
    int& head = heads_[static_cast<std::size_t>(bucket) & mask_];
    n.next = head;
    head = node;
    ++ring_count_;
  } else {
    far_.push_back(node);
    std::push_heap(far_.begin(), far_.end(), [this](int a, int b) { return later(a, b); });
  }
}

void ArrivalCalendar::insert_current(int node) {
  // Latest first: before the first item that is not later than this one.
  const auto at = std::lower_bound(current_.begin(), current_.end(), node,
                                   [this](int a, int b) { return later(a, b); });
  current_.insert(at, node);
}

void ArrivalCalendar::sort_current() {
  // Latest first. A served bucket holds a few items: insertion sort, without std::sort's call
  // and set-up; many (equal times, a rebuild) take std::sort.
  if (current_.size() > 16) {
    std::sort(current_.begin(), current_.end(), [this](int a, int b) { return later(a, b); });
    return;
  }
  for (std::size_t k = 1; k < current_.size(); ++k) {
    const int node = current_[k];
    std::size_t at = k;
    for (; at > 0 && later(node, current_[at - 1]); --at) current_[at] = current_[at - 1];
    current_[at] = node;
  }
}

void ArrivalCalendar::push(double time, int queue) {
  const int node = allocate(time, queue);
  if (size_ == 0) {  // ring and far_ are empty: serve this item's bucket
    cur_ = bucket_of(time);
    current_.push_back(node);
  } else if (bucket_of(time) <= cur_) {
    insert_current(node);
  } else {
    place(node);
  }
  ++size_;
  if (size_ > 2 * nb_) rebuild();
  update_next();
}

void ArrivalCalendar::refill() {
  assert(current_.empty() && size_ > 0);
  const auto by_time = [this](int a, int b) { return later(a, b); };
  for (;;) {
    if (ring_count_ == 0)  // nothing within one turn: on to the earliest far item's bucket
      cur_ = bucket_of(nodes_[static_cast<std::size_t>(far_.front())].time);
    else
      ++cur_;
    // The far items that are now within one turn of the ring (or in cur_ itself).
    while (!far_.empty() &&
           static_cast<std::uint64_t>(
               bucket_of(nodes_[static_cast<std::size_t>(far_.front())].time) - cur_) < nb_) {
      const int node = far_.front();
      std::pop_heap(far_.begin(), far_.end(), by_time);
      far_.pop_back();
      place(node);
    }
    int& head = heads_[static_cast<std::size_t>(cur_) & mask_];
    for (int node = head; node != kNone;) {
      current_.push_back(node);
      node = nodes_[static_cast<std::size_t>(node)].next;
      --ring_count_;
    }
    head = kNone;
    if (!current_.empty()) break;
    ++skipped_;
  }
  sort_current();
  prefetch_ahead();
  ++served_;
  served_items_ += current_.size();
  if (pops_ < nb_) return;
  // About one turn of items served: re-measure the width if the buckets were mostly empty
  // (stepping over slots) or too full (sorting many), else start counting again.
  const bool narrow = skipped_ > 2 * served_;
  const bool wide =
      static_cast<double>(served_items_) > 4.0 * kPerBucket * static_cast<double>(served_);
  if (narrow || wide) {
    rebuild();
  } else {
    pops_ = skipped_ = served_ = served_items_ = 0;
  }
}

void ArrivalCalendar::prefetch_ahead() const {
  // The nodes of a slot are scattered over the pool: a list walked only when its bucket is
  // served would wait for each node in turn. Instead the walk is spread over the buckets
  // before: the head of the slot kAhead buckets on is fetched, one node further along the
  // slot before it (its head fetched at the last refill), and so on.
  for (std::size_t depth = 0; depth < kAhead; ++depth) {
    int node =
        heads_[static_cast<std::size_t>(cur_ + static_cast<std::int64_t>(kAhead - depth)) & mask_];
    for (std::size_t step = 0; step < depth && node != kNone; ++step)
      node = nodes_[static_cast<std::size_t>(node)].next;
    if (node != kNone) __builtin_prefetch(&nodes_[static_cast<std::size_t>(node)]);
  }
}

void ArrivalCalendar::rebuild() {
  ++rebuilds_;
  scratch_.assign(current_.begin(), current_.end());
  for (int& head : heads_) {
    for (int node = head; node != kNone; node = nodes_[static_cast<std::size_t>(node)].next)
      scratch_.push_back(node);
    head = kNone;
  }
  scratch_.insert(scratch_.end(), far_.begin(), far_.end());
  current_.clear();
  far_.clear();
  ring_count_ = 0;
  const std::size_t m = scratch_.size();
  assert(m == size_);
  nb_ = std::max(kMinBuckets, std::bit_ceil(m));
  mask_ = nb_ - 1;
  heads_.assign(nb_, kNone);
  pops_ = skipped_ = served_ = served_items_ = 0;
  if (m == 0) return;
  const auto earlier = [this](int a, int b) { return later(b, a); };
  const double first =
      nodes_[static_cast<std::size_t>(*std::min_element(scratch_.begin(), scratch_.end(), earlier))]
          .time;
  if (m >= 2) {
    // The mean gap among the earliest eighth: the density where the buckets are served.
    const std::size_t k = std::max<std::size_t>(1, m / 8);
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch_.end(), earlier);
    const double gap =
        (nodes_[static_cast<std::size_t>(scratch_[k])].time - first) / static_cast<double>(k);
    // Equal or infinite times measure nothing: the width stays (any width orders exactly).
    if (gap > 0.0 && std::isfinite(gap) && std::isfinite(1.0 / (kPerBucket * gap)))
      inverse_width_ = 1.0 / (kPerBucket * gap);
  }
  cur_ = bucket_of(first);
  for (int node : scratch_) place(node);
  sort_current();
}

std::uint64_t ArrivalCalendar::storage_bytes() const {
  return nodes_.capacity() * sizeof(Node) +
         (heads_.capacity() + current_.capacity() + far_.capacity() + scratch_.capacity()) *
             sizeof(int);
}

}  // namespace popsim
