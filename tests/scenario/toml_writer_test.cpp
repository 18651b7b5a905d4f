// ScenarioDocument::to_toml: the document with its overrides as text that reads back to the
// same document, every double exactly.
#include <gtest/gtest.h>

#include <string>

#include "popsim/core/error.hpp"
#include "popsim/scenario/document.hpp"
#include "test_paths.hpp"

namespace popsim {
namespace {

const std::string kScenario = R"(# a comment, which is not kept
name = "written \"back\""
[game]
kind = "matrix"
A = [[0.0, -1.0, 2.0], [2.0, 0.0, -1.0], [-1.0, 2.0, 0.0]]
c = [0.1, 0.30000000000000004, 1e-300]
[rate]
policy = "table"
table = [[0, 1.5], [4, 0.25]]
[agents]
N = 1000
[ensemble]
)";

TEST(ScenarioToml, ReadsBackToTheSameDocument) {
  ScenarioDocument document = ScenarioDocument::from_text(kScenario, "s.toml");
  document.set(Override{"time.horizon", "12.5"});
  const std::string text = document.to_toml();
  const ScenarioDocument again = ScenarioDocument::from_text(text, "again.toml");
  EXPECT_EQ(again.to_toml(), text);
  const Scenario a = document.read(), b = again.read();
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(std::get<LinearGame>(a.game.model()).c, std::get<LinearGame>(b.game.model()).c);
  EXPECT_EQ(b.time.horizon, 12.5);
  EXPECT_EQ(b.agents.N, 1000);
  EXPECT_TRUE(b.ensemble.present);  // an empty table stays a table
  EXPECT_EQ(std::get<RateTableSpec>(a.populations[0].rate).table,
            std::get<RateTableSpec>(b.populations[0].rate).table);
}

// [[population]] tables are written back as an array of inline tables, which reads back to
// the same populations.
TEST(ScenarioToml, PopulationsReadBack) {
  const std::string path =
      std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/populations/classes.toml";
  ScenarioDocument document = ScenarioDocument::from_file(path);
  document.set(Override{"population[2].rate.lambda", "0.05"});
  const Scenario a = document.read();
  const Scenario b = ScenarioDocument::from_text(document.to_toml(), "again.toml").read();
  ASSERT_EQ(b.population_count(), 2);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(a.populations[p].name, b.populations[p].name);
    EXPECT_EQ(a.populations[p].mass, b.populations[p].mass);
    EXPECT_EQ(std::get<FixedRateSpec>(a.populations[p].rate).lambda,
              std::get<FixedRateSpec>(b.populations[p].rate).lambda);
  }
  EXPECT_EQ(std::get<FixedRateSpec>(b.populations[1].rate).lambda, 0.05);
  EXPECT_EQ(b.coupling, Coupling::kShared);
}

TEST(ScenarioToml, NumbersInShortestRoundTripForm) {
  const std::string text = ScenarioDocument::from_text(kScenario, "s.toml").to_toml();
  EXPECT_NE(text.find("c = [0.1, 0.30000000000000004, 1e-300]"), std::string::npos) << text;
  EXPECT_NE(text.find("N = 1000\n"), std::string::npos) << text;        // an integer stays one
  EXPECT_NE(text.find("[0.0, -1.0, 2.0]"), std::string::npos) << text;  // a float stays one
  EXPECT_NE(text.find("name = \"written \\\"back\\\"\""), std::string::npos) << text;
  EXPECT_EQ(text.find("comment"), std::string::npos);
}

}  // namespace
}  // namespace popsim
