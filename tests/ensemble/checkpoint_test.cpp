// The checkpoint: records round-trip bit for bit, a torn or damaged record is dropped, the
// log refuses another plan, and a batch resumed from it gives the same statistics bytes.
#include "popsim/ensemble/checkpoint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/io/ensemble_csv.hpp"

namespace popsim {
namespace {

namespace fs = std::filesystem;

// A path of 3 strategies whose values come from `engine` (and some awkward doubles).
Trajectory noisy_path(Engine& engine, Index rows = 12) {
  Trajectory path(3);
  Vector x(3), y(3);
  for (Index row = 0; row < rows; ++row) {
    x << uniform01(engine), uniform01(engine) * 1e-300, -0.0;
    y << std::numeric_limits<double>::denorm_min(), exponential1(engine), 1.0 / 3.0;
    const double lambda =
        row == 3 ? std::numeric_limits<double>::quiet_NaN() : 0.1 * static_cast<double>(row);
    path.append(0.1 * static_cast<double>(row), x, y, lambda);
  }
  return path;
}

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

void expect_same_bits(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.strategies(), b.strategies());
  for (Index row = 0; row < a.rows(); ++row) {
    EXPECT_EQ(bits(a.time(row)), bits(b.time(row)));
    EXPECT_EQ(bits(a.lambda(row)), bits(b.lambda(row)));
    for (Index i = 0; i < a.strategies(); ++i) {
      EXPECT_EQ(bits(a.x(row)[i]), bits(b.x(row)[i]));
      EXPECT_EQ(bits(a.y(row)[i]), bits(b.y(row)[i]));
    }
  }
}

std::string three_records(std::vector<ReplicateRecord>& records) {
  std::string bytes;
  for (int r = 0; r < 3; ++r) {
    Engine engine = stream(5, static_cast<std::uint64_t>(r));
    records.push_back({r % 2, r, 1000u + static_cast<std::uint64_t>(r), noisy_path(engine)});
    append_record(bytes, records.back());
  }
  return bytes;
}

TEST(ReplicateRecord, RoundTripIsBitExact) {
  std::vector<ReplicateRecord> written;
  const std::string bytes = three_records(written);
  const DecodedRecords decoded = decode_records(bytes);
  EXPECT_FALSE(decoded.damaged_tail);
  EXPECT_EQ(decoded.valid_bytes, bytes.size());
  ASSERT_EQ(decoded.records.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(decoded.records[k].ensemble, written[k].ensemble);
    EXPECT_EQ(decoded.records[k].replicate, written[k].replicate);
    EXPECT_EQ(decoded.records[k].events, written[k].events);
    expect_same_bits(decoded.records[k].path, written[k].path);
  }
}

TEST(ReplicateRecord, ATornLastRecordIsDroppedAtEveryCut) {
  std::vector<ReplicateRecord> written;
  const std::string bytes = three_records(written);
  const std::size_t two = decode_records(bytes).valid_bytes - (bytes.size() / 3);
  for (std::size_t cut = two + 1; cut < bytes.size(); cut += 37) {
    const DecodedRecords decoded = decode_records(std::string_view(bytes).substr(0, cut));
    EXPECT_EQ(decoded.records.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(decoded.valid_bytes, two);
    EXPECT_TRUE(decoded.damaged_tail);
  }
}

TEST(ReplicateRecord, ADamagedByteStopsDecodingThere) {
  std::vector<ReplicateRecord> written;
  std::string bytes = three_records(written);
  const std::size_t one = bytes.size() / 3;
  bytes[one + 100] = static_cast<char>(bytes[one + 100] ^ 0x10);  // inside record 2's payload
  const DecodedRecords decoded = decode_records(bytes);
  EXPECT_EQ(decoded.records.size(), 1u);
  EXPECT_EQ(decoded.valid_bytes, one);
  EXPECT_TRUE(decoded.damaged_tail);
}

class CheckpointLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("popsim_checkpoint_" + std::to_string(::getpid()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  const nlohmann::ordered_json plan_{{"command", "ensemble"}, {"replicates", 3}};
  fs::path out_;
};

TEST_F(CheckpointLogTest, ResumeReadsWhatWasAppendedAndCutsATornTail) {
  std::vector<ReplicateRecord> written;
  three_records(written);
  {
    CheckpointLog log(out_, plan_, false);
    EXPECT_TRUE(log.take_finished().empty());
    log.append(written[0]);
    log.append(written[1]);
    EXPECT_EQ(log.records_written(), 2u);
  }
  {  // a process killed halfway through its third append
    std::ofstream tail(out_ / ".checkpoint" / "replicates.log", std::ios::binary | std::ios::app);
    tail << "PSR1 half a record";
  }
  {
    CheckpointLog log(out_, plan_, true);
    EXPECT_EQ(log.resumed_records(), 2u);
    EXPECT_TRUE(log.dropped_damaged_tail());
    const auto finished = log.take_finished();
    ASSERT_EQ(finished.size(), 2u);
    expect_same_bits(finished[1].path, written[1].path);
    log.append(written[2]);  // follows the last intact record
  }
  CheckpointLog log(out_, plan_, true);
  EXPECT_EQ(log.resumed_records(), 3u);
  EXPECT_FALSE(log.dropped_damaged_tail());
  log.remove();
  EXPECT_FALSE(fs::exists(out_ / ".checkpoint"));
}

TEST_F(CheckpointLogTest, AnotherPlanOrNoResumeIsRefused) {
  { CheckpointLog log(out_, plan_, false); }
  const nlohmann::ordered_json other{{"command", "ensemble"}, {"replicates", 4}};
  try {
    CheckpointLog log(out_, other, true);
    FAIL() << "another plan was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("replicates"), std::string::npos) << e.what();
  }
  try {
    CheckpointLog log(out_, plan_, false);
    FAIL() << "a checkpoint was overwritten without --resume";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(CheckpointLog(out_, plan_, true));
}

TEST(ResumedBatch, GivesTheSameStatisticsBytesAndRunsOnlyTheMissingReplicates) {
  const std::vector<EnsembleRequest> requests{{7, 11}, {5, 12}};
  auto run_one = [](int, int replicate, Engine& engine) {
    return ReplicateOutcome{noisy_path(engine), static_cast<std::uint64_t>(replicate)};
  };
  auto csv = [](const BatchResult& result, std::size_t e) {
    const Game game = Game::rps(1.0, 2.0);
    const Protocol protocol{Smith{0.25}};
    const std::vector<Vector> equilibria{Vector::Constant(3, 1.0 / 3.0)};
    return ensemble_csv(ensemble_statistics(result.stores[e], {game, protocol, equilibria}, 2));
  };
  const BatchResult whole = run_batch(requests, 2, run_one);

  // First attempt: dies at replicate 3 of ensemble 1; what finished is kept, as on disk.
  std::vector<ReplicateRecord> kept;
  std::mutex mutex;
  BatchOptions first;
  first.on_finished = [&](const ReplicateRecord& record) {
    std::string bytes;
    append_record(bytes, record);
    const std::lock_guard lock(mutex);
    kept.push_back(std::move(decode_records(bytes).records.front()));
  };
  EXPECT_THROW(run_batch(
                   requests, 1,
                   [&](int e, int r, Engine& engine) {
                     if (e == 1 && r == 3) throw std::runtime_error("killed");
                     return run_one(e, r, engine);
                   },
                   std::move(first)),
               std::runtime_error);
  // One thread takes the tasks in list order: all 7 of ensemble 0, then replicates 0, 1, 2 of
  // ensemble 1 finished before (1, 3) failed, and nothing after it ran.
  ASSERT_EQ(kept.size(), 10u);
  std::sort(kept.begin(), kept.end(), [](const ReplicateRecord& a, const ReplicateRecord& b) {
    return std::pair(a.ensemble, a.replicate) < std::pair(b.ensemble, b.replicate);
  });
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const int ensemble = k < 7 ? 0 : 1;
    const int replicate = k < 7 ? static_cast<int>(k) : static_cast<int>(k) - 7;
    EXPECT_EQ(kept[k].ensemble, ensemble) << k;
    EXPECT_EQ(kept[k].replicate, replicate) << k;
  }

  std::atomic<int> reruns{0};
  const std::size_t kept_count = kept.size();
  BatchOptions second;
  second.finished = std::move(kept);
  const BatchResult resumed = run_batch(
      requests, 2,
      [&](int e, int r, Engine& engine) {
        ++reruns;
        return run_one(e, r, engine);
      },
      std::move(second));
  EXPECT_EQ(static_cast<std::size_t>(reruns.load()), 12u - kept_count);
  EXPECT_EQ(csv(resumed, 0), csv(whole, 0));
  EXPECT_EQ(csv(resumed, 1), csv(whole, 1));
  EXPECT_EQ(resumed.events, whole.events);
}

TEST(ResumedBatch, ARecordOutsideThePlanIsAnError) {
  std::vector<ReplicateRecord> finished(1);
  finished[0].ensemble = 0;
  finished[0].replicate = 9;
  EXPECT_THROW(start_batch({{3, 1}}, finished), RuntimeFailure);
}

}  // namespace
}  // namespace popsim
