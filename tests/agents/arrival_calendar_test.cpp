// The calendar queue of arrival times (ArrivalCalendar) pops exactly in the order of a binary
// heap of (time, pair) (std::priority_queue here), earliest first and the lower pair on equal
// times, on random streams of pushes and pops: with ties, equal times, far-future items beyond
// one turn of the ring, resizes in both directions and emptying and refilling.
#include "popsim/agents/detail/arrival_calendar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "popsim/core/random.hpp"

namespace popsim {
namespace {

using Item = std::pair<double, int>;
using Reference = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;

// Pushes and pops on both, checking every pop (time and pair) and the sizes; the bytes held stay
// within the calendar's bound for the peak number of items.
class Twin {
 public:
  explicit Twin(double width) : calendar_(width) {}

  void push(double time, int queue) {
    calendar_.push(time, queue);
    reference_.push({time, queue});
    peak_ = std::max(peak_, reference_.size());
    check_front();
  }
  void pop() {
    ASSERT_FALSE(reference_.empty());
    const Item expected = reference_.top();
    reference_.pop();
    ASSERT_EQ(calendar_.next_time(), expected.first);
    ASSERT_EQ(calendar_.pop(), expected.second) << "at time " << expected.first;
    ++pops_;
    check_front();
  }
  void drain() {
    while (!reference_.empty()) pop();
    EXPECT_TRUE(calendar_.empty());
    EXPECT_EQ(calendar_.next_time(), std::numeric_limits<double>::infinity());
  }
  const ArrivalCalendar& calendar() const { return calendar_; }
  std::size_t size() const { return reference_.size(); }
  std::size_t pops() const { return pops_; }

 private:
  void check_front() {
    ASSERT_EQ(calendar_.size(), reference_.size());
    if (reference_.empty()) return;
    ASSERT_EQ(calendar_.next_time(), reference_.top().first);
    ASSERT_EQ(calendar_.next_queue(), reference_.top().second);
    ASSERT_LE(calendar_.storage_bytes(),
              ArrivalCalendar::kFixedBytes + ArrivalCalendar::kBytesPerItemBound * peak_);
  }

  ArrivalCalendar calendar_;
  Reference reference_;
  std::size_t peak_ = 0;
  std::size_t pops_ = 0;
};

// A simulation-like stream: m items in transit, each pop followed by a push at now + delay.
void run_steady(Twin& twin, Engine& rng, std::size_t m, std::size_t pops,
                const std::function<double(Engine&)>& delay, double now) {
  while (twin.size() < m) twin.push(now + delay(rng), static_cast<int>(rng() % 6));
  for (std::size_t k = 0; k < pops; ++k) {
    const double t = twin.calendar().next_time();
    twin.pop();
    twin.push(t + delay(rng), static_cast<int>(rng() % 6));
  }
}

TEST(ArrivalCalendar, PopsInTheHeapsOrderOnASteadyStream) {
  Engine rng = stream(7, 0);
  Twin twin(0.5);
  run_steady(
      twin, rng, 20000, 200000,
      [](Engine& r) { return 1.0 + std::floor(8.0 * uniform01(r)) * exponential1(r); }, 0.0);
  EXPECT_GE(twin.calendar().rebuilds(), 1u) << "the first width was far too wide: re-measured";
  // About kPerBucket mean gaps at the front: the gaps are ~ 1e-4 here, far below 0.5.
  EXPECT_LT(twin.calendar().width(), 0.01);
  EXPECT_GE(twin.calendar().slots(), 16384u);
  twin.drain();
}

TEST(ArrivalCalendar, TiesPopTheLowerPairFirst) {
  // Times on a coarse grid: many items share a time (and a bucket), on different pairs.
  Engine rng = stream(8, 0);
  Twin twin(1.0);
  run_steady(
      twin, rng, 5000, 50000, [](Engine& r) { return 0.25 * std::floor(1.0 + 8.0 * uniform01(r)); },
      0.0);
  twin.drain();
  // Every item at one time: the pair alone orders them.
  for (int k = 0; k < 3000; ++k) twin.push(5.0, static_cast<int>(rng() % 50));
  for (int k = 0; k < 1000; ++k) twin.pop();
  for (int k = 0; k < 1000; ++k) twin.push(5.0, static_cast<int>(rng() % 50));
  twin.drain();
}

TEST(ArrivalCalendar, ResizesInBothDirections) {
  Engine rng = stream(9, 0);
  Twin twin(0.01);
  const auto delay = [](Engine& r) { return 2.0 * exponential1(r); };
  run_steady(twin, rng, 100000, 10000, delay, 0.0);
  const std::size_t grown = twin.calendar().slots();
  EXPECT_GE(grown, 65536u);
  // Pop most of them without refilling: the ring shrinks again.
  while (twin.size() > 300) twin.pop();
  EXPECT_LE(twin.calendar().slots(), 4096u);
  EXPECT_LT(twin.calendar().slots(), grown);
  const double now = twin.calendar().next_time();
  run_steady(twin, rng, 50000, 20000, delay, now);  // and grows back
  EXPECT_GE(twin.calendar().slots(), 32768u);
  twin.drain();
}

TEST(ArrivalCalendar, FarFutureItemsBeyondOneTurnOfTheRing) {
  Engine rng = stream(10, 0);
  Twin twin(0.001);
  const double infinity = std::numeric_limits<double>::infinity();
  // Near items, and items many turns ahead (up to beyond 2^62 widths, and +infinity).
  for (int k = 0; k < 2000; ++k) twin.push(uniform01(rng), k % 4);
  for (double far : {1e3, 1e3, 5e4, 1e9, 1e300, infinity, infinity})
    twin.push(far, static_cast<int>(rng() % 4));
  for (int k = 0; k < 20000; ++k) {
    // A mix of pops and pushes at later times, some far beyond the ring.
    const double now = twin.calendar().next_time();
    twin.pop();
    const double ahead = (k % 97 == 0) ? 1e4 * uniform01(rng) : exponential1(rng);
    if (std::isfinite(now)) twin.push(now + ahead, static_cast<int>(rng() % 4));
    if (twin.size() == 0) break;
  }
  twin.drain();
}

TEST(ArrivalCalendar, EmptiesAndRefills) {
  Twin twin(0.1);
  twin.push(3.0, 1);
  twin.pop();
  EXPECT_TRUE(twin.calendar().empty());
  twin.drain();
  // Refilled before and after where it was: any order of times is served exactly.
  twin.push(1.0, 2);
  twin.push(0.5, 0);
  twin.push(7.5, 3);
  twin.push(0.5, 1);
  twin.pop();
  twin.push(0.75, 0);  // in the bucket being served
  twin.push(0.0, 5);   // before it
  twin.drain();
  Engine rng = stream(11, 0);
  for (int round = 0; round < 5; ++round) {  // fill, drain, fill at a later time
    for (int k = 0; k < 3000; ++k)
      twin.push(100.0 * round + exponential1(rng), static_cast<int>(rng() % 3));
    twin.drain();
  }
  EXPECT_GE(twin.pops(), 15000u);
}

TEST(ArrivalCalendar, EqualTimesAcrossARebuild) {
  // Thousands of items at a few given times (agents arriving at given times, initial.y_arrival)
  // among random ones: the gap measured at the front is 0, the width stays, the order is exact.
  Engine rng = stream(12, 0);
  Twin twin(0.05);
  for (int k = 0; k < 20000; ++k) twin.push(k % 3 == 0 ? 0.5 : (k % 3 == 1 ? 1.5 : 1.0), k % 6);
  for (int k = 0; k < 5000; ++k) twin.push(2.0 * uniform01(rng), k % 6);
  run_steady(
      twin, rng, 25000, 30000, [](Engine& r) { return exponential1(r); }, 0.0);
  twin.drain();
}

}  // namespace
}  // namespace popsim
