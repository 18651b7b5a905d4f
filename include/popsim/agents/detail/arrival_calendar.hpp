// A calendar queue (Brown 1988) of arrival times: the agents in transit with random transit
// times, each an (arrival time, pair), popped earliest first and, on equal times, lower pair
// first: exactly the order of a binary heap of (time, pair), so a simulation draws and pops as
// it did on the heap, byte for byte.
//
// Time is cut into buckets of width w, about kPerBucket mean gaps between arrivals at the front,
// so that the next bucket holds a few items; a ring of nb slots holds the buckets of the next
// nb w of time (a linked list per slot through one pool of nodes), so a departure links its
// node into its slot and an arrival takes the next node from a few sorted ones: O(1) per item
// whatever the number m in transit, where the heap paid O(log m) dependent, mispredicted steps.
// Three places, one for each item:
//   current_  every item in buckets <= cur_ (the bucket being served), sorted latest first:
//             the next arrival is its back;
//   the ring  items in buckets cur_ + 1 .. cur_ + nb - 1, slot = bucket mod nb;
//   far_      items in buckets >= cur_ + nb (beyond one turn of the ring): a binary heap; they
//             move into the ring as cur_ advances.
// Buckets are increasing in time (t * (1 / w) rounds monotonically), so every item of the ring
// and far_ is later than every item of current_: the back of current_ is the earliest item.
// When the number in transit drifts (beyond 2 nb or below nb / 8), or the served buckets are
// mostly empty or too full, the calendar is rebuilt with nb ~ m and w from the items' own gaps.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace popsim {

class ArrivalCalendar {
 public:
  // `width` is the first bucket width (until the first rebuild measures the gaps): > 0.
  explicit ArrivalCalendar(double width);

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  // The earliest arrival time, +infinity when empty.
  double next_time() const { return next_; }
  // The pair of the earliest item (only when not empty).
  int next_queue() const { return nodes_[static_cast<std::size_t>(current_.back())].queue; }

  // An item arriving at `time` (finite or +infinity, >= 0) on pair `queue` (>= 0), any order.
  void push(double time, int queue);
  // Removes the earliest item (the lower pair on equal times) and returns its pair; only when
  // not empty.
  int pop() {
    assert(!current_.empty());
    const int node = current_.back();
    current_.pop_back();
    const int queue = nodes_[static_cast<std::size_t>(node)].queue;
    release(node);
    --size_;
    ++pops_;
    if (current_.empty() && size_ > 0) refill();
    if (size_ < nb_ / 8 && nb_ > kMinBuckets) rebuild();
    update_next();
    return queue;
  }

  // What the calendar holds in memory (capacities: the storage grows to its peak and stays).
  std::uint64_t storage_bytes() const;
  // At most this many bytes per item at the peak number m in transit, whatever the times, plus
  // kFixedBytes: a node per item (16 bytes); an index (4) in current_ and in far_, either of
  // which may hold every item at some time, and in the rebuild's scratch; at most 2 m ring slots
  // (4 each); every vector at most twice its peak by doubling.
  static constexpr std::size_t kBytesPerItemBound = 2 * (16 + 4 + 4 + 4 + 4);
  static constexpr std::size_t kFixedBytes = 4 * 64 * 2;

  // The number of ring slots and the bucket width now (for tests).
  std::size_t slots() const { return nb_; }
  double width() const { return 1.0 / inverse_width_; }
  // Rebuilds so far (for tests).
  std::uint64_t rebuilds() const { return rebuilds_; }

  // Items per bucket at the front after a rebuild: a served bucket sorts a few.
  static constexpr double kPerBucket = 3.0;
  static constexpr std::size_t kMinBuckets = 64;

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr int kNone = -1;
  // Buckets from here on are one bucket (times beyond 2^62 w, +infinity included).
  static constexpr std::int64_t kLastBucket = std::int64_t{1} << 62;

  struct Node {
    double time;
    int queue;
    int next;  // the next node of its slot's list, or of the free list
  };

  std::int64_t bucket_of(double time) const {
    const double scaled = time * inverse_width_;
    return scaled < static_cast<double>(kLastBucket) ? static_cast<std::int64_t>(scaled)
                                                     : kLastBucket;
  }
  // a is later than b: time, then pair (the heap's order reversed).
  bool later(int a, int b) const {
    const Node& x = nodes_[static_cast<std::size_t>(a)];
    const Node& y = nodes_[static_cast<std::size_t>(b)];
    return x.time > y.time || (x.time == y.time && x.queue > y.queue);
  }
  int allocate(double time, int queue);
  void release(int node) {
    nodes_[static_cast<std::size_t>(node)].next = free_;
    free_ = node;
  }
  // Puts a node where its bucket says (current_ unsorted: the caller sorts).
  void place(int node);
  void insert_current(int node);
  void sort_current();
  // Starts fetching the nodes of the next few slots (they are scattered over the pool).
  void prefetch_ahead() const;
  // current_ is empty and items remain: serves the next non-empty bucket (and rebuilds when
  // the buckets served lately were mostly empty or too full).
  void refill();
  // Re-measures w from the items' gaps and nb from their number, and re-places every item.
  void rebuild();
  void update_next() {
    next_ = current_.empty() ? kInfinity : nodes_[static_cast<std::size_t>(current_.back())].time;
  }

  std::vector<Node> nodes_;
  std::vector<int> heads_;    // per ring slot: its first node, kNone when empty
  std::vector<int> current_;  // the served items, latest first
  std::vector<int> far_;      // a heap of the items beyond the ring, earliest on top
  std::vector<int> scratch_;  // a rebuild's items
  int free_ = kNone;
  std::size_t size_ = 0;
  std::size_t ring_count_ = 0;
  std::size_t nb_ = kMinBuckets;
  std::size_t mask_ = kMinBuckets - 1;
  std::int64_t cur_ = 0;
  double inverse_width_;
  double next_ = kInfinity;
  // Since the last rebuild: pops, empty slots stepped over, buckets served and their items.
  std::uint64_t pops_ = 0, skipped_ = 0, served_ = 0, served_items_ = 0;
  std::uint64_t rebuilds_ = 0;
};

}  // namespace popsim
