#include "popsim/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "popsim/core/error.hpp"
#include "popsim/scenario/load.hpp"

namespace popsim {
namespace {

const std::string kMinimal = "[game]\nkind = \"rps\"\n";

// Parses `text` expecting an InputError; returns it for inspection.
InputError parse_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parse_scenario(text, "s.toml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

TEST(Scenario, DefaultsOfTheContract) {
  const Scenario s = parse_scenario(kMinimal, "dir/paper-x.toml");
  EXPECT_EQ(s.name, "paper-x");
  EXPECT_EQ(s.strategies(), 3);
  EXPECT_EQ(s.populations[0].protocol.kind(), "smith");
  EXPECT_DOUBLE_EQ(s.populations[0].protocol.scale(), 0.25);
  EXPECT_DOUBLE_EQ(s.populations[0].delays.d(0, 2), 2.0);
  EXPECT_DOUBLE_EQ(s.populations[0].x0[1], 1.0 / 3.0);
  EXPECT_TRUE(std::holds_alternative<FixedRateSpec>(s.populations[0].rate));
  EXPECT_DOUBLE_EQ(s.time.horizon, 30.0);
  EXPECT_DOUBLE_EQ(s.time.output_step, 0.1);
  EXPECT_DOUBLE_EQ(s.meanfield.step, 0.01);
  EXPECT_EQ(s.agents.N, 100000);
  EXPECT_EQ(s.agents.seed, 1u);
  EXPECT_EQ(s.ensemble.replicates, 64);
  EXPECT_FALSE(s.ensemble.present);
  EXPECT_FALSE(s.validate.present);
}

TEST(Scenario, ReadsEveryKind) {
  const Scenario s = parse_scenario(R"(
name = "m"
[game]
kind = "matrix"
A = [[0, 1], [1, 0]]
c = [0.5, 0]
[protocol]
kind = "smith"
rho = 0.5
[delays]
kind = "matrix"
d = [[0, 1.5], [2, 0]]
[initial]
x = [0.25, 0.75]
[rate]
policy = "algorithm1"
lambda = 2
delta = 0.1
M = 3
[agents]
N = 1e6
method = "tau-leap"
[ensemble]
replicates = 8
[validate]
N = [100, 1000]
)",
                                    "m.toml");
  EXPECT_EQ(s.game.kind(), "matrix");
  EXPECT_EQ(s.populations[0].protocol.kind(), "smith");
  EXPECT_DOUBLE_EQ(s.populations[0].delays.d(1, 0), 2.0);
  ASSERT_TRUE(std::holds_alternative<Algorithm1Spec>(s.populations[0].rate));
  EXPECT_DOUBLE_EQ(*std::get<Algorithm1Spec>(s.populations[0].rate).M, 3.0);
  EXPECT_FALSE(std::get<Algorithm1Spec>(s.populations[0].rate).B.has_value());
  EXPECT_EQ(s.agents.N, 1000000);
  EXPECT_TRUE(s.ensemble.present);
  EXPECT_EQ(s.validate.N.size(), 2u);
}

TEST(Scenario, LogitTakesEtaNotRho) {
  const Scenario s =
      parse_scenario(kMinimal + "[protocol]\nkind = \"logit\"\neta = 0.2\n", "s.toml");
  EXPECT_EQ(s.populations[0].protocol.kind(), "logit");
  EXPECT_DOUBLE_EQ(s.populations[0].protocol.scale(), 0.2);
  const InputError e = parse_error(kMinimal + "[protocol]\nkind = \"logit\"\nrho = 0.2\n");
  EXPECT_EQ(e.where().key, "protocol.rho");
}

TEST(Scenario, OverridesWinAndAreTyped) {
  const Scenario s = parse_scenario(kMinimal, "s.toml",
                                    {{"agents.N", "1000000"},
                                     {"protocol.kind", "bnn"},
                                     {"initial.x", "[0.5, 0.25, 0.25]"},
                                     {"rate.lambda", "0.5"}});
  EXPECT_EQ(s.agents.N, 1000000);
  EXPECT_EQ(s.populations[0].protocol.kind(), "bnn");
  EXPECT_DOUBLE_EQ(s.populations[0].x0[0], 0.5);
  EXPECT_DOUBLE_EQ(initial_lambda(s.populations[0].rate), 0.5);
}

// 2 * 10^6 output rows: refused by default (the message names --force), accepted with the
// forced limits; 2 * 10^8 is refused even then.
TEST(Scenario, ForceLiftsTheOutputRowLimit) {
  const std::string text = kMinimal + "[time]\nhorizon = 20000.0\noutput_step = 0.01\n";
  try {
    parse_scenario(text, "rows.toml");
    ADD_FAILURE() << "2e6 rows were accepted without --force";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "time.output_step");
    EXPECT_NE(e.reason().find("--force allows up to 10^8"), std::string::npos) << e.reason();
  }
  const Scenario forced = parse_scenario(text, "rows.toml", {}, ScenarioLimits::forced());
  EXPECT_DOUBLE_EQ(forced.time.horizon / forced.time.output_step, 2e6);
  EXPECT_THROW(
      parse_scenario(text, "rows.toml", {{"time.horizon", "2000000.0"}}, ScenarioLimits::forced()),
      InputError);
}

struct BadCase {
  const char* name;
  std::string text;
  long line;             // expected line (0: do not check)
  const char* key;       // expected key in the message
  const char* fragment;  // expected part of the reason
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, NamesLineKeyAndWhatIsAllowed) {
  const BadCase& c = GetParam();
  const InputError e = parse_error(c.text);
  EXPECT_EQ(e.where().file, "s.toml");
  if (c.line > 0) {
    EXPECT_EQ(e.where().line, c.line) << e.what();
  }
  EXPECT_EQ(e.where().key, c.key) << e.what();
  EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    ErrorPaths, BadScenario,
    ::testing::Values(
        BadCase{"malformed", "[game]\nkind = \"rps\n", 2, "", "not valid TOML"},
        BadCase{"unknown_key", kMinimal + "[agents]\nN = 10\nseeed = 3\n", 5, "agents.seeed",
                "unknown key"},
        BadCase{"unknown_section", kMinimal + "[agent]\nN = 10\n", 3, "agent", "unknown key"},
        BadCase{"wrong_type", kMinimal + "[agents]\nN = \"many\"\n", 4, "agents.N", "whole number"},
        BadCase{"negative_delay",
                kMinimal + "[delays]\nkind = \"matrix\"\nd = [[0,1,1],[1,0,-1],[1,1,0]]\n", 5,
                "delays.d[1][2]", ">= 0"},
        BadCase{"nan_delay", kMinimal + "[delays]\nkind = \"uniform\"\nvalue = nan\n", 5,
                "delays.value", "finite"},
        BadCase{"inadmissible_rho", kMinimal + "[protocol]\nrho = 0.3\n", 4, "protocol.rho",
                "largest admissible value is 0.25"},
        BadCase{"off_simplex", kMinimal + "[initial]\nx = [0.5, 0.3, 0.1]\n", 4, "initial.x",
                "simplex"},
        BadCase{"wrong_length", kMinimal + "[initial]\nx = [0.5, 0.5]\n", 4, "initial.x",
                "needs 3 entries"},
        BadCase{"non_square", "[game]\nkind = \"matrix\"\nA = [[0, 1, 2], [1, 0, 2]]\n", 3,
                "game.A", "square"},
        BadCase{"ragged", "[game]\nkind = \"matrix\"\nA = [[0, 1], [1]]\n", 3, "game.A",
                "same length"},
        BadCase{"one_strategy", "[game]\nkind = \"matrix\"\nA = [[1]]\n", 3, "game.A",
                "at least 2 strategies"},
        BadCase{"no_game", "[agents]\nN = 5\n", 0, "game", "required"},
        BadCase{"no_kind", "[game]\na = 1\n", 1, "game.kind", "required"},
        BadCase{"unknown_game", "[game]\nkind = \"poker\"\n", 2, "game.kind", "allowed: rps"},
        BadCase{"zero_horizon", kMinimal + "[time]\nhorizon = 0\n", 4, "time.horizon", "> 0"},
        BadCase{"too_many_rows", kMinimal + "[time]\nhorizon = 1e9\noutput_step = 0.1\n", 5,
                "time.output_step", "output rows"},
        BadCase{"huge_N", kMinimal + "[agents]\nN = 2000000000000\n", 4, "agents.N", "10^12"},
        BadCase{"bad_delta", kMinimal + "[rate]\npolicy = \"algorithm1\"\ndelta = 0.5\n", 5,
                "rate.delta", "0 < delta < 1/2"},
        BadCase{"delta_with_fixed", kMinimal + "[rate]\ndelta = 0.1\n", 4, "rate.delta",
                "unknown key"},
        BadCase{"algorithm1_needs_smith",
                kMinimal + "[protocol]\nkind = \"bnn\"\n[rate]\npolicy = \"algorithm1\"\n", 6,
                "rate.policy", "smith"},
        BadCase{"validate_one_size", kMinimal + "[validate]\nN = [100]\n", 4, "validate.N",
                "at least two"},
        BadCase{"name_with_slash", "name = \"a/b\"\n" + kMinimal, 1, "name", "folder name"},
        // Found by hand and by the fuzzer (tests/fuzz): bounds on sizes, work and memory.
        BadCase{"name_with_newline", "name = \"a\\nb\"\n" + kMinimal, 1, "name",
                "control characters"},
        BadCase{"huge_payoff", "[game]\nkind = \"rps\"\na = 1e101\n", 3, "game.a",
                "magnitude at most 1e100"},
        BadCase{"tiny_step", kMinimal + "[meanfield]\nstep = 1e-9\n", 4, "meanfield.step",
                "3e+10 steps"},
        BadCase{"tiny_delay", kMinimal + "[delays]\nkind = \"uniform\"\nvalue = 1e-9\n", 5,
                "delays.value", "shortest positive delay"},
        BadCase{"long_history", kMinimal + "[delays]\nscale = 1e6\n", 4, "delays.scale",
                "at most 10^7"},
        BadCase{"tiny_control_step", kMinimal + "[agents]\ncontrol_step = 1e-9\n", 4,
                "agents.control_step", "control points"},
        BadCase{"tiny_tau", kMinimal + "[agents]\nmethod = \"tau-leap\"\ntau = 1e-9\n", 5,
                "agents.tau", "tau-leap steps"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Scenario, OverrideErrorsNameTheOption) {
  const InputError e = parse_error(kMinimal, {{"agents.N", "-5"}});
  EXPECT_EQ(e.where().file, "command line");
  EXPECT_EQ(e.where().key, "--set agents.N");
  const InputError typo = parse_error(kMinimal, {{"agents.NN", "5"}});
  EXPECT_NE(std::string(typo.what()).find("unknown key"), std::string::npos);
  const InputError bad = parse_error(kMinimal, {{"initial.x", "[0.5,"}});
  EXPECT_NE(std::string(bad.what()).find("not a TOML value"), std::string::npos);
}

// toml++ copies no source positions with a table, and a document is copied when overridden:
// an error in a key of the file must still name its line after any --set.
TEST(Scenario, FileLinesSurviveOverrides) {
  const std::string text = kMinimal + "[protocol]\nrho = 9\n";  // rho on line 4
  EXPECT_EQ(parse_error(text).where().line, 4);
  const InputError e = parse_error(text, {{"agents.N", "100"}});
  EXPECT_EQ(e.where().file, "s.toml");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().key, "protocol.rho");
}

TEST(Scenario, AnOverrideIsOneValue) {
  const InputError e = parse_error(kMinimal, {{"agents.N", "5\nseed = 3"}});
  EXPECT_EQ(e.where().key, "--set agents.N");
  EXPECT_NE(std::string(e.what()).find("not a TOML value"), std::string::npos);
}

TEST(Scenario, TauIsBoundedOnlyForTauLeap) {
  EXPECT_NO_THROW(parse_scenario(kMinimal + "[agents]\ntau = 1e-9\n", "s.toml"));
}

// n x n payoffs 1e100 everywhere: the payoffs never differ, so any rho is admissible, and
// Algorithm 1's M = (1 + 2 rho B sqrt(n)) n |d| overflows for rho = 1e100 at n = 100.
TEST(Scenario, Algorithm1ConstantMustBeFinite) {
  const int n = 100;
  std::string row = "[";
  for (int j = 0; j < n; ++j) row += j == 0 ? "1e100" : ", 1e100";
  row += "]";
  std::string A = "[" + row;
  for (int i = 1; i < n; ++i) A += ", " + row;
  A += "]";
  const std::string text = "[game]\nkind = \"matrix\"\nA = " + A +
                           "\n[protocol]\nrho = 1e100\n[delays]\nkind = \"uniform\"\n"
                           "value = 1e100\n[time]\nhorizon = 1e100\noutput_step = 1e100\n"
                           "[meanfield]\nstep = 1e100\n[agents]\ncontrol_step = 1e100\n";
  EXPECT_NO_THROW(parse_scenario(text, "s.toml"));  // the fixed rate does not need M
  const InputError e = parse_error(text + "[rate]\npolicy = \"algorithm1\"\n");
  EXPECT_EQ(e.where().key, "rate.M");
  EXPECT_NO_THROW(parse_scenario(text + "[rate]\npolicy = \"algorithm1\"\nM = 1\n", "s.toml"));
}

TEST(Scenario, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scenario("/nonexistent/x.toml"), InputError);
}

}  // namespace
}  // namespace popsim
