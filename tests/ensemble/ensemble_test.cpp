// The engine with synthetic replicates: seeds are data, results do not depend on threads.
#include "popsim/ensemble/ensemble.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/io/ensemble_csv.hpp"

namespace popsim {
namespace {

// A random walk on the simplex of 3 strategies driven only by `engine`; the row count is fixed
// and its cost varies with the replicate, as a simulator's does.
Trajectory random_path(Engine& engine, int replicate) {
  Trajectory path(3);
  Vector x = Vector::Constant(3, 1.0 / 3.0), y = Vector::Zero(3);
  for (int row = 0; row <= 20; ++row) {
    const int spin = 100 * (replicate % 5);  // unequal costs
    double u = uniform01(engine);
    for (int k = 0; k < spin; ++k) u = 0.5 * (u + uniform01(engine));
    x[0] = 0.2 + 0.3 * u;
    x[1] = 0.5 * (1.0 - x[0]);
    x[2] = 1.0 - x[0] - x[1];
    path.append(0.1 * row, x, y, 1.0 + exponential1(engine));
  }
  return path;
}

std::string csv_with_threads(int threads, int replicates, std::uint64_t seed) {
  const ReplicateStore store = run_ensemble(replicates, threads, seed, random_path);
  const Game game = Game::rps(1.0, 2.0);
  const Protocol protocol{Smith{0.25}};
  const std::vector<Vector> equilibria{Vector::Constant(3, 1.0 / 3.0)};
  return ensemble_csv(ensemble_statistics(store, {game, protocol, equilibria}, threads));
}

TEST(Ensemble, CsvIsByteIdenticalForOneAndTwoThreads) {
  const std::string one = csv_with_threads(1, 37, 42);
  EXPECT_EQ(one, csv_with_threads(2, 37, 42));
  EXPECT_EQ(one, csv_with_threads(3, 37, 42));
  EXPECT_NE(one, csv_with_threads(2, 37, 43));  // and the seed matters
}

TEST(Ensemble, ReplicateRDrawsFromStreamSeedR) {
  std::vector<std::uint64_t> first(16);
  run_ensemble(16, 2, 7, [&](Engine& engine, int replicate) {
    first[static_cast<std::size_t>(replicate)] = engine();
    return random_path(engine, replicate);
  });
  for (int r = 0; r < 16; ++r) {
    Engine expected = stream(7, static_cast<std::uint64_t>(r));
    EXPECT_EQ(first[static_cast<std::size_t>(r)], expected()) << "replicate " << r;
  }
}

TEST(Ensemble, SeveralEnsemblesShareThePoolAndTheStreams) {
  std::atomic<int> calls{0};
  const auto stores =
      run_ensembles({{3, 9}, {5, 9}, {1, 9}}, 2, [&](int ensemble, int replicate, Engine& e) {
        ++calls;
        Trajectory path = random_path(e, replicate);
        // Mark the ensemble in lambda of row 0 so the test can see which one ran.
        Trajectory marked(3);
        for (Index row = 0; row < path.rows(); ++row)
          marked.append(path.time(row), path.x(row), path.y(row),
                        row == 0 ? ensemble : path.lambda(row));
        return marked;
      });
  EXPECT_EQ(calls.load(), 9);
  ASSERT_EQ(stores.size(), 3u);
  EXPECT_EQ(stores[1].replicates(), 5);
  for (int e = 0; e < 3; ++e) {
    EXPECT_TRUE(stores[static_cast<std::size_t>(e)].complete());
    EXPECT_EQ(stores[static_cast<std::size_t>(e)].lambda(0, 0), e);
  }
  // Replicate 0 of every ensemble used the same stream: same x path.
  EXPECT_EQ(stores[0].x(0, 7)[0], stores[1].x(0, 7)[0]);
  EXPECT_EQ(stores[0].x(0, 7)[0], stores[2].x(0, 7)[0]);
}

TEST(Ensemble, EachEnsembleUsesItsOwnSeed) {
  const auto stores =
      run_ensembles({{2, 1}, {2, 2}}, 2, [](int, int r, Engine& e) { return random_path(e, r); });
  const ReplicateStore alone = run_ensemble(2, 1, 2, random_path);
  EXPECT_EQ(stores[1].x(1, 5)[0], alone.x(1, 5)[0]);
  EXPECT_NE(stores[0].x(1, 5)[0], stores[1].x(1, 5)[0]);
}

TEST(Ensemble, StoreKeepsPathsExactly) {
  ReplicateStore store = run_ensemble(4, 2, 3, random_path);
  for (int r = 0; r < 4; ++r) {
    Engine engine = stream(3, static_cast<std::uint64_t>(r));
    const Trajectory path = random_path(engine, r);
    for (Index row = 0; row < path.rows(); ++row) {
      EXPECT_EQ(store.x(r, row)[1], path.x(row)[1]);
      EXPECT_EQ(store.y(r, row)[2], path.y(row)[2]);
      EXPECT_EQ(store.lambda(r, row), path.lambda(row));
    }
  }
  EXPECT_EQ(ReplicateStore::bytes_needed(4, 21, 3), 4u * 21u * 6u * 8u);
  EXPECT_GE(store.bytes(), ReplicateStore::bytes_needed(4, 21, 3));
}

TEST(Ensemble, MemoryBoundOfTheIssueFitsInOneGiB) {
  // 10^4 replicates, 3 strategies, 1000 output times (1001 rows): 480.5 MB of primary values.
  EXPECT_LT(ReplicateStore::bytes_needed(10000, 1001, 3), std::size_t{1} << 29);
}

TEST(Ensemble, AReplicateOnAnotherGridIsAnError) {
  EXPECT_THROW(run_ensemble(4, 2, 1,
                            [](Engine& engine, int replicate) {
                              Trajectory path = random_path(engine, replicate);
                              if (replicate != 3) return path;
                              Trajectory shorter(3);
                              shorter.append(0.0, path.x(0), path.y(0), 1.0);
                              return shorter;
                            }),
               RuntimeFailure);
}

TEST(Ensemble, AnExceptionInAReplicateReachesTheCaller) {
  EXPECT_THROW(run_ensemble(8, 2, 1,
                            [](Engine& engine, int replicate) -> Trajectory {
                              if (replicate == 5) throw std::runtime_error("boom");
                              return random_path(engine, replicate);
                            }),
               std::runtime_error);
}

TEST(Ensemble, AStopRequestInterruptsTheRun) {
  std::atomic<int> started{0};
  request_stop();
  EXPECT_THROW(run_ensemble(8, 2, 1,
                            [&](Engine& engine, int replicate) {
                              ++started;
                              return random_path(engine, replicate);
                            }),
               Interrupted);
  clear_stop_request();
  EXPECT_EQ(started.load(), 0);
}

TEST(Ensemble, BadCountsAreInputErrors) {
  EXPECT_THROW(check_replicates(0, "--replicates"), InputError);
  EXPECT_THROW(check_threads(0, "--threads"), InputError);
  EXPECT_NO_THROW(check_threads(default_threads(), "--threads"));
}

}  // namespace
}  // namespace popsim
