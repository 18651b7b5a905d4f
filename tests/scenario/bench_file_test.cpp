// Reading bench files: tools/scenarios/tuning/tiny_bench.toml and malformed variants.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "popsim/core/error.hpp"
#include "popsim/scenario/bench_file.hpp"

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

}  // namespace
}  // namespace popsim
