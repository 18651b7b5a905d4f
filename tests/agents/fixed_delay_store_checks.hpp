// Checks that both fixed-delay stores (PairQueues, DelayQueues) must pass: they hand out every
// arrival in the order of one sorted store of (time, transit queue), the exact engine's order.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim::testing {

// Departures on random pairs at increasing times must come out sorted by arrival time (ties
// by queue index), whatever pair they are on.
template <class Queues>
void expect_arrivals_in_time_order(Index strategies) {
  Queues queues(Delays::abs_diff(strategies, 0.7));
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

// The store against a sorted set of (time, queue), with every kind of tie: agents on the road
// at t = 0 on every pair (given in pair order, each pair's in time order), departures several
// at a time on a grid of quarter time units (arrival times tie within one delay's FIFO and
// across delays), and arrivals taken in between, as the engine does (every arrival due by the
// next departure first).
template <class Queues>
void expect_the_order_of_one_sorted_store(Index strategies) {
  Queues queues(Delays::abs_diff(strategies, 0.5));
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
  take_due(std::numeric_limits<double>::infinity());
  EXPECT_EQ(queues.total(), 0);
}

}  // namespace popsim::testing
