// Reading bench files: tools/scenarios/tuning/tiny_bench.toml and malformed variants.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <variant>

#include "popsim/core/error.hpp"
#include "popsim/scenario/bench_file.hpp"
#include "test_paths.hpp"

namespace popsim {
namespace {

const std::string kTuning = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/tuning/";

TEST(BenchFile, TinyBenchCasesAreGameMajorWithTheBenchSettings) {
  const BenchSpec spec = load_bench(kTuning + "tiny_bench.toml");
  EXPECT_EQ(spec.name, "tiny");
  ASSERT_EQ(spec.games, (std::vector<std::string>{"rps", "congestion"}));
  ASSERT_EQ(spec.policies, (std::vector<std::string>{"paper", "fixed-0.2"}));
  ASSERT_EQ(spec.cases.size(), 4u);
  EXPECT_EQ(spec.cases[1].game, "rps");
  EXPECT_EQ(spec.cases[1].policy, "fixed-0.2");
  ASSERT_TRUE(std::holds_alternative<FixedRateSpec>(spec.cases[1].problem.populations[0].rate));
  EXPECT_DOUBLE_EQ(std::get<FixedRateSpec>(spec.cases[1].problem.populations[0].rate).lambda, 0.2);
  EXPECT_DOUBLE_EQ(spec.cases[0].problem.time.horizon, 300.0);  // the bench's horizon
  EXPECT_DOUBLE_EQ(spec.cases[2].problem.time.horizon, 200.0);  // the game's own override
  EXPECT_DOUBLE_EQ(spec.cases[2].meanfield.step, 0.1);
  EXPECT_EQ(spec.cases[3].agents.N, 2000);
  EXPECT_EQ(spec.agents.replicates, 2);
  EXPECT_DOUBLE_EQ(spec.thresholds.transit, 0.001);
}

TEST(BenchFile, ErrorsNameTheBenchFileLineAndKey) {
  const std::string path = (std::filesystem::temp_directory_path() / "popsim_bad_bench.toml");
  std::ofstream(path) << "[[games]]\nfile = \"" << kTuning
                      << "rps.toml\"\n[[policies]]\nname = \"s\"\npolicy = \"step-down\"\n"
                         "gamma = 0\n";
  try {
    load_bench(path);
    FAIL() << "gamma = 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, 6);
    EXPECT_EQ(e.where().key, "policies[1].gamma");
  }
  std::filesystem::remove(path);
}

// hetero_bench.toml: one file serves several games (name, set), each class runs its own instance
// of a policy at rate_scale times its rates, and a game with a [shared_rate] gets the policy as
// its shared rate with the populations' kappa kept.
TEST(BenchFile, PopulationGamesScaleOrShareThePolicy) {
  const std::string populations = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/populations/";
  const BenchSpec spec = load_bench(populations + "hetero_bench.toml");
  ASSERT_EQ(spec.games.size(), 10u);
  EXPECT_EQ(spec.games[3], "hetero-r10");
  EXPECT_EQ(spec.games[8], "hetero-shared-r10");
  const auto find = [&](const std::string& game, const std::string& policy) -> const BenchCase& {
    for (const BenchCase& c : spec.cases)
      if (c.game == game && c.policy == policy) return c;
    throw std::runtime_error("no case " + game + " / " + policy);
  };
  const BenchCase& own = find("hetero-r10", "step-down");
  const auto& fast = std::get<StepDownSpec>(own.problem.populations[0].rate);
  const auto& slow = std::get<StepDownSpec>(own.problem.populations[1].rate);
  EXPECT_DOUBLE_EQ(fast.lambda, 1.0);
  EXPECT_DOUBLE_EQ(slow.lambda, 0.1);
  EXPECT_DOUBLE_EQ(slow.lambda_min, 0.0001);  // rates scale, the other parameters do not
  EXPECT_DOUBLE_EQ(slow.gamma, fast.gamma);
  EXPECT_FALSE(own.problem.shared_rate);
  const BenchCase& shared = find("hetero-shared-r100", "fixed-0.2");
  ASSERT_TRUE(shared.problem.shared_rate);
  EXPECT_DOUBLE_EQ(std::get<FixedRateSpec>(*shared.problem.shared_rate).lambda, 0.2);
  EXPECT_DOUBLE_EQ(shared.problem.populations[1].kappa, 0.01);  // from the game's set = [...]
}

TEST(BenchFile, RateScaleNeedsOneFactorPerPopulation) {
  const std::string populations = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/populations/";
  const std::string path = (std::filesystem::temp_directory_path() / "popsim_bad_scale.toml");
  std::ofstream(path) << "[[games]]\nfile = \"" << populations
                      << "hetero.toml\"\nrate_scale = [1.0]\n[[policies]]\nname = \"f\"\n"
                         "policy = \"fixed\"\n";
  try {
    load_bench(path);
    FAIL() << "a rate_scale of one factor for two populations was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "games[1].rate_scale");
    EXPECT_NE(std::string(e.what()).find("one factor per population (2)"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace popsim
