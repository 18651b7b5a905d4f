// Every input the fuzzer ever crashed on (tests/fuzz/regressions/) and every seed of its corpus,
// replayed through the same checks as the fuzz target, in the ordinary (and sanitizer) test
// suite: each must be rejected with a located InputError or accepted and analysed cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../under_sanitizer.hpp"
#include "scenario_exercise.hpp"
#include "test_paths.hpp"

namespace popsim {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<fs::path> files_in(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Returns how many inputs were accepted.
int replay(const fs::path& folder) {
  int accepted = 0;
  for (const fs::path& file : files_in(folder)) {
    SCOPED_TRACE(file.string());
    try {
      accepted += fuzz::exercise(read_bytes(file)) ? 1 : 0;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": " << e.what();
    }
  }
  return accepted;
}

const fs::path kFuzzFolder = fs::path(POPSIM_SOURCE_DIR) / "tests" / "fuzz";

TEST(FuzzRegressions, EveryPastFindingIsHandled) {
  ASSERT_FALSE(files_in(kFuzzFolder / "regressions").empty());
  replay(kFuzzFolder / "regressions");
}

// The corpus of the one-CPU-hour campaign (README.md there): inputs that each reach code no
// other input reached, replayed on the code as it is now.
TEST(FuzzRegressions, CampaignCorpusIsHandled) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "replayed by fuzz_replay_seeds in the sanitizer build (about a minute there)";
#endif
  const auto inputs = files_in(kFuzzFolder / "campaign");
  ASSERT_GT(inputs.size(), 900u);
  EXPECT_GT(replay(kFuzzFolder / "campaign"), 0);
}

TEST(FuzzRegressions, ValidSeedsAreAccepted) {
  const auto seeds = files_in(kFuzzFolder / "corpus");
  ASSERT_FALSE(seeds.empty());
  EXPECT_EQ(replay(kFuzzFolder / "corpus"), static_cast<int>(seeds.size()));
}

// The admissible-scale check of the loader took seconds for 1000 strategies (minutes under the
// sanitizers) while it formed the n x n switch matrix at each of the n + 1 vertices; it now
// takes the largest row directly. For Smith on a congestion game the vertices give the exact
// answer, which must equal 1 / the largest row sum of the protocol's own matrix there.
TEST(FuzzRegressions, AdmissibleScaleAgreesWithTheSwitchMatrix) {
  const Index n = 40;
  Vector alpha(n), beta(n);
  for (Index i = 0; i < n; ++i) {
    alpha[i] = std::sin(static_cast<double>(i));  // deterministic, unequal payoffs
    beta[i] = 0.5 + std::cos(static_cast<double>(3 * i)) * 0.25;
  }
  const Game game = Game::congestion(alpha, beta, 1.5);
  const Protocol smith(Smith{1.0});
  double largest = 0.0;
  for (Index k = -1; k < n; ++k) {
    const Vector x = k < 0 ? Vector(Vector::Zero(n)) : Vector(Vector::Unit(n, k));
    const Matrix P = smith.switch_probabilities(x, game.payoff(x));
    largest = std::max(largest, P.rowwise().sum().maxCoeff());
  }
  const AdmissibleScale scale = admissible_scale(game, smith);
  EXPECT_TRUE(scale.exact);
  EXPECT_NEAR(scale.value * largest, 1.0, 1e-14);  // rounding of sums of 40 terms
}

TEST(FuzzRegressions, OverrideLinesAreRead) {
  const auto overrides = fuzz::overrides_in("#@set a.b=1\n#@set =2\nx = 1\n#@set c=[1, 2]");
  ASSERT_EQ(overrides.size(), 2u);
  EXPECT_EQ(overrides[0].key, "a.b");
  EXPECT_EQ(overrides[0].value, "1");
  EXPECT_EQ(overrides[1].key, "c");
  EXPECT_EQ(overrides[1].value, "[1, 2]");
  const auto unsets = fuzz::unsets_in("#@unset protocol.rho\n#@set a=1\n#@unset rate\n");
  EXPECT_EQ(unsets, (std::vector<std::string>{"protocol.rho", "rate"}));
}

}  // namespace
}  // namespace popsim
