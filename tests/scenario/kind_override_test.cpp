// Overrides that change a kind: the file's keys that only the old kind uses are dropped with a
// note, so that a protocol, a delay model, a game or a rate policy can be switched (and swept)
// from the command line; keys given on the command line are the user's and stay. --unset
// removes keys.
#include <gtest/gtest.h>

#include <string>

#include "popsim/core/error.hpp"
#include "popsim/scenario/document.hpp"

namespace popsim {
namespace {

const std::string kFile =
    "[game]\nkind = \"rps\"\na = 1.0\nb = 2.0\n"                    // lines 1-4
    "[protocol]\nkind = \"smith\"\nrho = 0.2\n"                     // lines 5-7
    "[delays]\nscale = 1.5\n"                                       // lines 8-9
    "[rate]\npolicy = \"step-down\"\ngamma = 0.4\nlambda = 0.5\n";  // lines 10-13

Scenario read_with(const std::vector<Override>& overrides,
                   std::vector<std::string>* notes = nullptr) {
  ScenarioDocument document = ScenarioDocument::from_text(kFile, "s.toml");
  document.set(overrides);
  if (notes != nullptr) *notes = document.notes();
  return document.scenario();
}

TEST(KindOverride, ProtocolKindDropsTheOldKindsKeysWithANote) {
  std::vector<std::string> notes;
  const Scenario s = read_with({{"protocol.kind", "logit"}}, &notes);
  EXPECT_EQ(s.populations[0].protocol.kind(), "logit");
  EXPECT_DOUBLE_EQ(s.populations[0].protocol.scale(), 0.1);  // logit's default eta
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0],
            "protocol.kind = \"logit\" drops the file's protocol.rho (s.toml:7), which logit "
            "does not use");
}

TEST(KindOverride, AKeyBothKindsUseStays) {
  std::vector<std::string> notes;
  const Scenario s = read_with({{"protocol.kind", "bnn"}}, &notes);
  EXPECT_EQ(s.populations[0].protocol.kind(), "bnn");
  EXPECT_DOUBLE_EQ(s.populations[0].protocol.scale(), 0.2);  // bnn reads rho too
  EXPECT_TRUE(notes.empty());
}

TEST(KindOverride, DelaysRateAndGame) {
  std::vector<std::string> notes;
  const Scenario s = read_with({{"delays.kind", "none"},
                                {"rate.policy", "fixed"},
                                {"game.kind", "matrix"},
                                {"game.A", "[[0, 1, -1], [-1, 0, 1], [1, -1, 0]]"}},
                               &notes);
  EXPECT_EQ(s.populations[0].delays.max(), 0.0);
  EXPECT_DOUBLE_EQ(initial_lambda(s.populations[0].rate), 0.5);  // fixed keeps lambda, drops gamma
  EXPECT_EQ(s.game.kind(), "matrix");
  ASSERT_EQ(notes.size(), 3u);
  EXPECT_NE(notes[0].find("delays.scale (s.toml:9)"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("rate.gamma (s.toml:12)"), std::string::npos) << notes[1];
  EXPECT_EQ(notes[1].find("rate.lambda"), std::string::npos) << notes[1];
  EXPECT_NE(notes[2].find("game.a (s.toml:3), game.b (s.toml:4)"), std::string::npos) << notes[2];
}

// delays.law is a kind too: its shape keys go with it, in [delays] and in [[delays.pair]].
TEST(KindOverride, TransitLawsDropTheirShapeKeys) {
  const std::string file =
      "[game]\nkind = \"rps\"\n"                                             // lines 1-2
      "[delays]\nlaw = \"erlang\"\nshape = 4\n"                              // lines 3-5
      "[[delays.pair]]\nfrom = 0\nto = 2\nlaw = \"lognormal\"\ncv = 0.5\n";  // lines 6-10
  ScenarioDocument document = ScenarioDocument::from_text(file, "s.toml");
  document.set(std::vector<Override>{{"delays.law", "fixed"}, {"delays.pair[1].law", "uniform"}});
  const Scenario s = document.scenario();
  EXPECT_TRUE(s.populations[0].delays.law.is_fixed());
  EXPECT_EQ(s.populations[0].delays.law_of(0, 2).family, TransitFamily::kUniform);
  ASSERT_EQ(document.notes().size(), 2u);
  EXPECT_EQ(document.notes()[0],
            "delays.law = \"fixed\" drops the file's delays.shape (s.toml:5), which fixed does "
            "not use");
  EXPECT_NE(document.notes()[1].find("delays.pair[1].cv"), std::string::npos)
      << document.notes()[1];
  // erlang -> gamma keeps shape (both read it).
  ScenarioDocument gamma = ScenarioDocument::from_text(file, "s.toml");
  gamma.set(std::vector<Override>{{"delays.law", "gamma"}});
  EXPECT_DOUBLE_EQ(gamma.scenario().populations[0].delays.law.shape, 4.0);
  EXPECT_TRUE(gamma.notes().empty());
}

TEST(KindOverride, KeysGivenOnTheCommandLineStay) {
  // rho was asked for on the command line: logit does not read it, and that is an error.
  try {
    read_with({{"protocol.rho", "0.1"}, {"protocol.kind", "logit"}});
    FAIL() << "protocol.rho given with --set was dropped silently";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "--set protocol.rho");
  }
}

TEST(KindOverride, AnUnknownKindDropsNothingAndIsNamed) {
  try {
    read_with({{"protocol.kind", "smtih"}});
    FAIL() << "an unknown protocol was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown protocol 'smtih'"), std::string::npos)
        << e.what();
  }
}

TEST(KindOverride, UnsetRemovesKeysAndSections) {
  ScenarioDocument document = ScenarioDocument::from_text(kFile, "s.toml");
  document.unset({"protocol.rho", "rate"});
  const Scenario s = document.scenario();
  EXPECT_DOUBLE_EQ(s.populations[0].protocol.scale(), 0.25);     // smith's default rho
  EXPECT_DOUBLE_EQ(initial_lambda(s.populations[0].rate), 1.0);  // the default fixed rate
  try {
    document.unset({"protocol.eta"});
    FAIL() << "unset of a key the scenario does not have";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "--unset protocol.eta");
  }
}

}  // namespace
}  // namespace popsim
