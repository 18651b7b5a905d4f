// What a popsim.Scenario holds: the scenario document (its TOML with the overrides applied) and,
// instead of its [game], optionally a game object (a Python callable). Everything that turns it
// into checked Scenarios goes through here, so that the game is put in and the messages name
// the input as the command line would.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "popsim/model/game.hpp"
#include "popsim/scenario/check.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/plan.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::python {

class ScenarioHandle {
 public:
  static ScenarioHandle from_file(const std::string& path);
  // `source` labels the messages ("<string>"); `lines` false when the text was generated (from
  // a dict), so that messages name the key without a line of a text the user never saw.
  static ScenarioHandle from_text(const std::string& text, const std::string& source, bool lines);

  void set(const std::string& key, const std::string& toml_value);
  void set_game(Game game) { game_ = std::move(game); }
  const std::optional<Game>& game() const { return game_; }
  std::string to_toml() const;
  const std::string& source() const { return document_.source(); }
  // The scenario's name (its file's stem by default; "scenario" for text), as read.
  std::string name() const;

  // The scenario, checked for what `uses` runs (ScenarioDocument::scenario with the game).
  Scenario load(Uses uses) const;
  // plan_ensembles and plan_validation of the document, with the game in every scenario.
  EnsemblePlan plan_ensembles(const std::vector<SweepAxis>& axes,
                              std::optional<int> replicates) const;
  std::vector<Scenario> plan_validation(const std::vector<Count>& sizes) const;

 private:
  ScenarioHandle(ScenarioDocument document, bool from_file, bool lines)
      : document_(std::move(document)), from_file_(from_file), lines_(lines) {}

  // The document to read: with a game object, its [game] replaced by a stand-in of the same
  // size (every section sized by n then reads), which finish() replaces.
  ScenarioDocument readable() const;
  std::string name_of(const Scenario& scenario) const;
  // Puts the game in and checks again; names a text's scenario "scenario" rather than after
  // its label.
  void finish(Scenario& scenario, Uses uses) const;
  // Calls f, turning its InputError into the one the user should see (see from_text).
  template <class F>
  auto located(F&& f) const -> decltype(f());

  ScenarioDocument document_;
  std::optional<Game> game_;
  bool from_file_ = false;
  bool lines_ = true;
};

}  // namespace popsim::python
