#include "popsim/agents/detail/transit_queues.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "popsim/core/random.hpp"

namespace popsim {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

TEST(ArrivalQueue, KeepsFifoOrderAcrossBlocks) {
  BlockPool pool;
  ArrivalQueue a, b;
  std::deque<std::pair<double, int>> expected_a, expected_b;
  double next = 0.0;
  // Two queues interleaved on one pool, growing by one per round, so that blocks are taken,
  // handed back and reused by the other queue.
  for (int round = 0; round < 2000; ++round) {
    for (int k = 0; k < 3; ++k) {
      ArrivalQueue& q = k == 1 ? b : a;
      auto& e = k == 1 ? expected_b : expected_a;
      q.push(next, round % 7, pool);
      e.emplace_back(next, round % 7);
      next += 1.0;
    }
    ASSERT_EQ(a.front_time(), expected_a.front().first);
    ASSERT_EQ(a.front_queue(), expected_a.front().second);
    a.pop_front(pool);
    expected_a.pop_front();
    if (round % 3 == 0) {
      ASSERT_EQ(b.front_time(), expected_b.front().first);
      b.pop_front(pool);
      expected_b.pop_front();
    }
  }
  EXPECT_EQ(a.size(), expected_a.size());
  EXPECT_EQ(b.size(), expected_b.size());
  for (auto* fifo : {&a, &b}) {
    auto& e = fifo == &a ? expected_a : expected_b;
    while (!e.empty()) {
      ASSERT_EQ(fifo->front_time(), e.front().first);
      ASSERT_EQ(fifo->front_queue(), e.front().second);
      fifo->pop_front(pool);
      e.pop_front();
    }
    EXPECT_TRUE(fifo->empty());
  }
}

TEST(ArrivalQueue, MemoryFollowsThePeakOccupancy) {
  // 100 000 arrivals through one queue, at most 10 000 held at once: the pool holds about
  // 10 000 * 12 bytes (plus its last chunk), not 100 000.
  BlockPool pool;
  ArrivalQueue q;
  for (int k = 0; k < 100000; ++k) {
    q.push(k, 3, pool);
    if (k >= 10000) q.pop_front(pool);
  }
  const double bytes_per_agent = static_cast<double>(pool.bytes()) / 10000.0;
  EXPECT_GT(bytes_per_agent, 12.0);
  EXPECT_LT(bytes_per_agent, 16.5);  // 1024 / 84 = 12.2 per arrival, a quarter spare at most
  // Emptied and refilled: nothing new is allocated.
  const std::uint64_t before = pool.bytes();
  while (!q.empty()) q.pop_front(pool);
  for (int k = 0; k < 10000; ++k) q.push(k, 3, pool);
  EXPECT_EQ(pool.bytes(), before);
}

TEST(ArrivalQueue, ATieInTimeGoesBeforeTheHigherQueues) {
  // 200 arrivals at time 1 on queues 300, 299, ..., 101 (across three blocks, the head part
  // read out on the way), then one on queue 50 at time 1 and 2: (time, queue) order.
  BlockPool pool;
  ArrivalQueue q;
  EXPECT_TRUE(q.push(0.5, 7, pool));  // the front: the queue was empty
  EXPECT_FALSE(q.push(1.0, 300, pool));
  q.pop_front(pool);  // the head moves into the tied run's block
  for (int k = 299; k > 100; --k) EXPECT_TRUE(q.push(1.0, k, pool)) << k;  // each goes first
  q.pop_front(pool);  // queue 101 leaves; the tied run starts after the head now
  EXPECT_FALSE(q.push(1.0, 250, pool));
  EXPECT_TRUE(q.push(1.0, 50, pool));
  EXPECT_FALSE(q.push(2.0, 1, pool));
  std::vector<int> order;
  q.for_each([&](double t, int queue) {
    if (t == 1.0) order.push_back(queue);
  });
  std::vector<int> expected{50};
  for (int k = 102; k <= 300; ++k) {
    expected.push_back(k);
    if (k == 250) expected.push_back(250);
  }
  EXPECT_EQ(order, expected);
  for (const int queue : expected) {
    ASSERT_EQ(q.front_time(), 1.0);
    ASSERT_EQ(q.front_queue(), queue);
    q.pop_front(pool);
  }
  EXPECT_EQ(q.front_time(), 2.0);
  EXPECT_EQ(q.size(), 1u);
}

TEST(TransitQueues, OneQueuePerPairWithPositiveDelay) {
  Delays delays = Delays::matrix(Matrix::Zero(3, 3));
  delays.d(0, 1) = 1.0;
  delays.d(2, 0) = 0.5;
  delays.d(1, 2) = 1.0;
  const TransitQueues queues(delays);
  EXPECT_EQ(queues.queues(), 3);
  EXPECT_EQ(TransitQueues::delay_groups(delays), 2);          // 1 and 0.5
  EXPECT_EQ(queues.queue_of(0, 2), TransitQueues::kNoQueue);  // d = 0: no transit
  EXPECT_EQ(queues.queue_of(1, 1), TransitQueues::kNoQueue);
  const int q = queues.queue_of(2, 0);
  ASSERT_NE(q, TransitQueues::kNoQueue);
  EXPECT_EQ(queues.from(q), 2);
  EXPECT_EQ(queues.to(q), 0);
  EXPECT_EQ(queues.delay(q), 0.5);
  EXPECT_EQ(TransitQueues::delay_groups(Delays::abs_diff(30, 0.1)), 29);
}

// Departures on random pairs at increasing times must come out sorted by arrival time (ties
// by queue index), whatever pair they are on.
void expect_arrivals_in_time_order(Index strategies) {
  TransitQueues queues(Delays::abs_diff(strategies, 0.7));
  const int pairs = static_cast<int>(strategies * (strategies - 1));
  ASSERT_EQ(queues.queues(), pairs);
  Engine engine = stream(7, 0);
  std::vector<std::pair<double, int>> expected;
  double t = 0.0;
  for (int k = 0; k < 5000; ++k) {
    t += exponential1(engine) * 0.01;
    const int q = static_cast<int>(uniform01(engine) * pairs);
    queues.depart(q, t);
    expected.emplace_back(t + queues.delay(q), q);
  }
  EXPECT_EQ(queues.total(), 5000);
  std::sort(expected.begin(), expected.end());
  for (const auto& [time, queue] : expected) {
    ASSERT_EQ(queues.next_time(), time);
    ASSERT_EQ(queues.next_queue(), queue);
    ASSERT_EQ(queues.arrive(), queue);
  }
  EXPECT_EQ(queues.total(), 0);
  EXPECT_TRUE(std::isinf(queues.next_time()));
}

TEST(TransitQueues, ArrivalsInTimeOrderWithTheScanOfFewDelays) {
  expect_arrivals_in_time_order(3);  // 2 delays and the slot of t = 0: the scan
}

TEST(TransitQueues, ArrivalsInTimeOrderWithTheHeapOfManyDelays) {
  static_assert(12 > EarliestFront::kScanLimit);
  expect_arrivals_in_time_order(12);  // 11 delays and the slot of t = 0: the heap
}

// The store against a sorted set of (time, queue), with every kind of tie: agents on the road
// at t = 0 on every pair (given in pair order, each pair's in time order), departures several
// at a time on a grid of quarter time units (arrival times tie within one delay's FIFO and
// across delays), and arrivals taken in between, as the engine does (every arrival due by the
// next departure first).
void expect_the_order_of_one_sorted_store(Index strategies) {
  TransitQueues queues(Delays::abs_diff(strategies, 0.5));
  const int pairs = queues.queues();
  Engine engine = stream(11, 0);
  std::multiset<std::pair<double, int>> pending;
  for (int q = 0; q < pairs; ++q) {
    std::vector<double> times(static_cast<std::size_t>(uniform01(engine) * 6.0));
    for (double& t : times)  // on the grid in (0, d]: d itself ties with departures at t = 0
      t = std::max(0.25, std::ceil(uniform01(engine) * queues.delay(q) * 4.0) / 4.0);
    std::sort(times.begin(), times.end());
    for (double t : times) {
      queues.arrive_at(q, t);
      pending.emplace(t, q);
    }
  }
  const auto take_due = [&](double until) {
    while (!pending.empty() && pending.begin()->first <= until) {
      ASSERT_EQ(queues.next_time(), pending.begin()->first);
      ASSERT_EQ(queues.next_queue(), pending.begin()->second);
      ASSERT_EQ(queues.arrive(), pending.begin()->second);
      pending.erase(pending.begin());
    }
    ASSERT_TRUE(pending.empty() ? std::isinf(queues.next_time())
                                : queues.next_time() == pending.begin()->first);
  };
  double t = 0.0;
  for (int step = 0; step < 3000; ++step) {
    t += 0.25 * std::floor(uniform01(engine) * 2.0);  // 0 or a quarter: departures at one time
    take_due(t);
    const int q = static_cast<int>(uniform01(engine) * pairs);
    queues.depart(q, t);
    pending.emplace(t + queues.delay(q), q);
    ASSERT_EQ(queues.total(), static_cast<Count>(pending.size()));
  }
  take_due(kNever);
  EXPECT_EQ(queues.total(), 0);
}

TEST(TransitQueues, TiesLeaveInTheOrderOfOneSortedStore) {
  expect_the_order_of_one_sorted_store(3);   // the scan
  expect_the_order_of_one_sorted_store(12);  // the heap
}

TEST(EarliestFront, SameOrderInBothModes) {
  // Equal times on different slots, inserted out of order: both modes pop by (time, key).
  for (const int slots : {4, 12}) {
    EarliestFront front(slots);
    front.insert(3, 2.0, 30);
    front.insert(1, 2.0, 10);
    front.insert(2, 1.0, 40);
    EXPECT_EQ(front.slot(), 2);
    front.advance_top(kNever, 0);
    EXPECT_EQ(front.slot(), 1);
    EXPECT_EQ(front.key(), 10);
    EXPECT_EQ(front.time(), 2.0);
    front.advance_top(5.0, 5);
    EXPECT_EQ(front.slot(), 3);
    front.advance_earlier(1, 2.0, 20);  // slot 1 moves ahead of slot 3 (key 30)
    EXPECT_EQ(front.slot(), 1);
    front.advance_top(kNever, 0);
    EXPECT_EQ(front.slot(), 3);
    front.advance_earlier(3, 2.0, 29);  // the top slot itself
    EXPECT_EQ(front.key(), 29);
    front.advance_top(kNever, 0);
    EXPECT_TRUE(std::isinf(front.time()));
  }
}

TEST(TransitQueues, CountsInTransitPerDestination) {
  TransitQueues queues(Delays::abs_diff(3, 1.0));
  queues.depart(queues.queue_of(0, 2), 0.0);
  queues.depart(queues.queue_of(1, 2), 0.1);
  queues.depart(queues.queue_of(2, 0), 0.2);
  queues.arrive_at(queues.queue_of(2, 1), 0.05);
  CountVector to;
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 1, 2).finished());
  EXPECT_EQ(queues.storage_bytes(), 4 * sizeof(ArrivalBlock));  // the pool's first chunk
  EXPECT_EQ(queues.arrive(), queues.queue_of(2, 1));  // the one on the road at t = 0, at 0.05
  queues.in_transit_to(to);
  EXPECT_EQ(to, (CountVector(3) << 1, 0, 2).finished());
  EXPECT_EQ(queues.arrive(), queues.queue_of(1, 2));  // at 0.1 + 1, before 0 -> 2 at 0 + 2
  EXPECT_EQ(queues.arrive(), queues.queue_of(0, 2));
}

TEST(TransitQueues, MemoryOfTheMemoryEstimate) {
  // What memory_estimate assumes: 1024 / 84 bytes per agent in transit, at most two partly used
  // blocks per non-empty FIFO (one per distinct delay, one per pair for those on the road at
  // t = 0), a quarter spare for the pool's growth. 12 strategies, delays |i - j| / 4: 11 delays,
  // 132 pairs; 60 000 agents on the road at t = 0 (in pair order, as start_in_transit puts them),
  // then 60 000 departures over one time unit, none arrived yet.
  const Delays delays = Delays::abs_diff(12, 0.25);
  TransitQueues queues(delays);
  const int pairs = queues.queues();
  Engine engine = stream(3, 0);
  for (int q = 0; q < pairs; ++q) {
    std::vector<double> times(60000 / static_cast<std::size_t>(pairs) + 1);
    for (double& t : times) t = uniform01(engine) * queues.delay(q);
    std::sort(times.begin(), times.end());
    for (double t : times) queues.arrive_at(q, t);
  }
  for (int k = 0; k < 60000; ++k)
    queues.depart(static_cast<int>(uniform01(engine) * pairs), 0.25 + k / 60000.0 * 0.01);
  const double agents = static_cast<double>(queues.total());
  const double fifos = TransitQueues::delay_groups(delays) + pairs;
  const double bytes = static_cast<double>(queues.storage_bytes());
  EXPECT_GE(bytes, agents * 12.0);
  EXPECT_LE(bytes, 1.25 * (agents * 1024.0 / kArrivalsPerBlock + 2.0 * fifos * 1024.0));
}

#ifndef NDEBUG
// What the FIFOs rely on, checked in debug builds (the sanitizer builds run these): arrival
// times that never decrease per delay, and an arrival only when someone is in transit.
TEST(TransitQueuesDeathTest, AssertTheirOrderAssumptions) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        TransitQueues queues(Delays::abs_diff(3, 1.0));
        queues.depart(queues.queue_of(0, 1), 0.5);
        queues.depart(queues.queue_of(1, 2), 0.25);  // the same delay, earlier than before
      },
      "time >= last_time_");
  EXPECT_DEATH(
      {
        TransitQueues queues(Delays::abs_diff(3, 1.0));
        queues.arrive_at(queues.queue_of(0, 1), 0.5);
        queues.arrive_at(queues.queue_of(0, 1), 0.25);  // one pair's, out of order
      },
      "arrival >= fifo.back_time");
  EXPECT_DEATH(
      {
        TransitQueues queues(Delays::abs_diff(3, 1.0));
        queues.arrive();
      },
      "total_ > 0");
}
#endif

}  // namespace
}  // namespace popsim
