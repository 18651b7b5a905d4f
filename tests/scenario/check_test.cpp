// A scenario built in code, without TOML, goes through the same checks as a file and runs on
// every engine; a command checks only what it uses; key paths become file lines.
#include "popsim/scenario/check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "popsim/analysis/nash.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/scenario/load.hpp"
#include "popsim/scenario/run.hpp"

namespace popsim {
namespace {

// A 2-strategy coordination game with one delay, written out in code.
Scenario coordination() {
  Scenario s;
  s.name = "coordination";
  s.game = Game::matrix((Matrix(2, 2) << 1.0, 0.0, 0.0, 2.0).finished(), Vector::Zero(2));
  s.populations[0].protocol = Protocol(Smith{0.2});
  s.populations[0].delays = Delays::uniform(2, 0.5);
  s.populations[0].x0 = (Vector(2) << 0.7, 0.3).finished();
  s.populations[0].rate = StepDownSpec{.lambda = 1.0, .period = 2.0};
  s.time = {.horizon = 5.0, .output_step = 0.5};
  s.agents.N = 2000;
  s.agents.seed = 3;
  return s;
}

bool has_key(const Violations& violations, const std::string& key) {
  return std::any_of(violations.begin(), violations.end(),
                     [&](const Violation& v) { return v.key == key; });
}

TEST(ScenarioInCode, ChecksAndRunsOnEveryEngine) {
  const Scenario s = coordination();
  EXPECT_TRUE(check_scenario(s).empty());
  const MeanfieldResult meanfield = solve_meanfield(s);
  ASSERT_EQ(meanfield.path.rows(), 11);
  EXPECT_NEAR(meanfield.path.x(10).sum() + meanfield.path.y(10).sum(), 1.0, 1e-12);
  Engine engine = stream(s.agents.seed, 0);
  const SimulationResult one = simulate_agents(s, engine);
  ASSERT_EQ(one.path.rows(), 11);
  EXPECT_GT(one.events, 0u);
  const AgentEnsembles ensemble = run_agent_ensembles({s.agent_run()}, {3}, 2);
  ASSERT_EQ(ensemble.stores.front().replicates(), 3);
  // Replicate 0 of the ensemble is the single run on stream (seed, 0).
  for (Index row = 0; row < one.path.rows(); ++row)
    EXPECT_EQ(ensemble.stores.front().x(0, row)[0], one.path.x(row)[0]);
}

TEST(ScenarioInCode, OneBadValueGivesItsKeyPath) {
  Scenario s = coordination();
  s.populations[0].protocol = Protocol(Smith{-0.1});
  Violations violations = check_scenario(s);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations.front().key, "protocol.rho");
  EXPECT_EQ(violations.front().message, "must be > 0, got -0.1");
  try {
    require_valid(s);
    FAIL() << "an invalid scenario passed require_valid";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "protocol.rho");
    EXPECT_EQ(std::string(e.what()), "key 'protocol.rho': must be > 0, got -0.1");
  }

  s = coordination();
  s.populations[0].delays.d(1, 0) = -2.0;
  violations = check_scenario(s);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations.front().key, "delays.d[1][0]");

  s = coordination();
  s.populations[0].protocol =
      Protocol(Smith{0.8});  // the largest admissible rho is 1/2 for this game
  violations = check_scenario(s);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations.front().key, "protocol.rho");
  EXPECT_NE(violations.front().message.find("largest admissible value is 0.5"), std::string::npos)
      << violations.front().message;

  s = coordination();
  s.populations[0].rate = StepDownSpec{.gamma = 1.5};
  EXPECT_EQ(check_scenario(s).front().key, "rate.gamma");
}

TEST(CheckScenario, ACommandChecksOnlyWhatItUses) {
  Scenario s = coordination();
  s.agents.control_step = 1e-12;  // 5e12 control points: an agent simulation refuses it
  EXPECT_TRUE(check_scenario(s, Uses::kMeanfield).empty());
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kAgents), "agents.control_step"));
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kEverything), "agents.control_step"));
  EXPECT_NO_THROW(solve_meanfield(s));

  s = coordination();
  s.populations[0].delays = Delays::uniform(2, 1e6);  // 10^8 mean-field steps of history
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kMeanfield), "delays.d"));
  EXPECT_TRUE(check_scenario(s, Uses::kAgents).empty());
  Engine engine = stream(1, 0);
  EXPECT_NO_THROW(simulate_agents(s, engine));

  // Output and control steps without a common clock: the agents refuse them, the mean field
  // (which has no control step) does not look.
  s = coordination();
  s.agents.control_step = s.time.output_step / 3.14159265358979;
  EXPECT_TRUE(check_scenario(s, Uses::kMeanfield).empty());
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kAgents), "agents.control_step"));

  s = coordination();
  s.ensemble.replicates = 0;
  s.validate.N = {100};
  EXPECT_TRUE(check_scenario(s, Uses::kAgents | Uses::kMeanfield).empty());
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kEnsemble), "ensemble.replicates"));
  EXPECT_TRUE(has_key(check_scenario(s, Uses::kValidation), "validate.N"));
}

TEST(CheckScenario, FileLinesForKeyPaths) {
  const std::string text =
      "[game]\nkind = \"rps\"\n[protocol]\nrho = 0.25\n[delays]\nkind = \"abs_diff\"\n"
      "scale = 1e6\n[agents]\ncontrol_step = 0.01\n";
  // The mean field refuses 10^8 steps of history: reported against delays.scale, the key that
  // made the delay matrix, on its line.
  try {
    parse_scenario(text, "f.toml", {}, {}, Uses::kMeanfield);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "f.toml");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.where().key, "delays.scale");
  }
  EXPECT_NO_THROW(parse_scenario(text, "f.toml", {}, {}, Uses::kAgents));
  // A value given on the command line is named as such.
  try {
    parse_scenario(text, "f.toml", {{"protocol.rho", "2"}}, {}, Uses::kAgents);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "command line");
    EXPECT_EQ(e.where().key, "--set protocol.rho");
  }
  // A key the file does not set is located at its table.
  try {
    parse_scenario(text, "f.toml", {}, {}, Uses::kEverything);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "delays.scale");
  }
}

TEST(ScenarioOrigin, LocatesKeysTablesAndAliases) {
  ScenarioOrigin origin;
  origin.file = "s.toml";
  origin.lines = {{"delays", 4}, {"delays.kind", 5}, {"rate", 9}, {"rate.gamma", 10}};
  origin.aliases["delays.d"] = "delays.kind";
  origin.overridden = {"agents.N"};
  EXPECT_EQ(origin.locate("rate.gamma").line, 10);
  EXPECT_EQ(origin.locate("rate.period").line, 9);  // absent: its table's line
  EXPECT_EQ(origin.locate("rate.period").key, "rate.period");
  EXPECT_EQ(origin.locate("delays.d[0][1]").key, "delays.kind");
  EXPECT_EQ(origin.locate("delays.d[0][1]").line, 5);
  EXPECT_EQ(origin.locate("agents.N").file, "command line");
  EXPECT_EQ(origin.locate("time.horizon").line, 0);
}

}  // namespace
}  // namespace popsim
