// The earliest front (scan and tournament tree) against a brute-force minimum over the slots.
#include "popsim/agents/detail/earliest_front.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "popsim/core/random.hpp"

namespace popsim {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct Front {
  double time = kNever;
  int key = 0;
};

// Random inserts, advances of the top and fronts made earlier on `slots` slots, with times on a
// grid of quarter units and few keys, so that times tie across slots and (time, key) too (a key
// at the front of two slots: DelayQueues' slot of t = 0 and a delay's FIFO). After every
// operation the structure must report the least (time, key) and a slot that holds it (with a
// key at the front of two slots either is that arrival).
template <bool kKeyIsSlot>
void expect_the_brute_force_minimum(int slots, std::uint64_t seed) {
  BasicEarliestFront<kKeyIsSlot> front(slots);
  std::vector<Front> fronts(static_cast<std::size_t>(slots));
  Engine engine = stream(seed, static_cast<std::uint64_t>(slots));
  const auto draw = [&](int below) { return static_cast<int>(uniform01(engine) * below); };
  const auto key_for = [&](int slot) { return kKeyIsSlot ? slot : draw(4); };
  int non_empty = 0;
  for (int step = 0; step < 3000; ++step) {
    // the brute force: least time, then lower key
    int best = 0;
    for (int s = 1; s < slots; ++s) {
      const Front& a = fronts[static_cast<std::size_t>(s)];
      const Front& b = fronts[static_cast<std::size_t>(best)];
      if (a.time < b.time || (a.time == b.time && a.key < b.key)) best = s;
    }
    const Front& expected = fronts[static_cast<std::size_t>(best)];
    ASSERT_EQ(front.time(), expected.time) << "slots " << slots << " step " << step;
    if (expected.time < kNever) {
      ASSERT_EQ(front.key(), expected.key) << "slots " << slots << " step " << step;
      ASSERT_GE(front.slot(), 0);
      ASSERT_LT(front.slot(), slots);
      const Front& at = fronts[static_cast<std::size_t>(front.slot())];
      ASSERT_EQ(at.time, expected.time) << "slots " << slots << " step " << step;
      ASSERT_EQ(at.key, expected.key) << "slots " << slots << " step " << step;
    }
    const double now = expected.time < kNever ? expected.time : 0.0;
    const int op = draw(3);
    if (op == 0 && non_empty < slots) {  // a slot becomes non-empty
      int s = draw(slots);
      while (fronts[static_cast<std::size_t>(s)].time < kNever) s = (s + 1) % slots;
      const Front f{now + 0.25 * draw(4), key_for(s)};
      fronts[static_cast<std::size_t>(s)] = f;
      front.insert(s, f.time, f.key);
      ++non_empty;
    } else if (op == 1 && non_empty > 0) {  // the top's front leaves: a later one, or empty
      Front& top = fronts[static_cast<std::size_t>(front.slot())];
      if (draw(4) == 0) {
        top = Front{};
        --non_empty;
      } else {
        top = Front{top.time + 0.25 * draw(3), key_for(front.slot())};
      }
      front.advance_top(top.time, top.key);
    } else if (op == 2 && non_empty > 0) {  // a non-empty slot's front becomes earlier
      int s = draw(slots);
      while (!(fronts[static_cast<std::size_t>(s)].time < kNever)) s = (s + 1) % slots;
      Front& f = fronts[static_cast<std::size_t>(s)];
      if (!kKeyIsSlot && f.key > 0 && draw(2) == 0)
        f.key = draw(f.key);  // the same time, a lower key
      else if (f.time >= 0.25)
        f.time -= 0.25 * (1 + draw(static_cast<int>(f.time / 0.25)));
      else
        continue;
      front.advance_earlier(s, f.time, f.key);
    }
  }
}

TEST(EarliestFront, BruteForceMinimumWithTheScanAndTheTree) {
  static_assert(EarliestFront::kScanLimit < 130);
  for (int slots = 1; slots <= 130; ++slots) expect_the_brute_force_minimum<false>(slots, 5);
}

TEST(PairFront, BruteForceMinimumWithTheScanAndTheTree) {
  static_assert(PairFront::kScanLimit < 130);
  for (int slots = 1; slots <= 130; ++slots) expect_the_brute_force_minimum<true>(slots, 6);
}

}  // namespace
}  // namespace popsim
