// A scenario file as a document: its TOML parsed once, with `--set` overrides applied on top.
// Reading it gives a Scenario; copies are cheap until one of them is changed, so a sweep reads
// one document and derives every point from it (scenario/sweep.hpp). The TOML library stays
// behind this interface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "popsim/scenario/check.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

class ScenarioDocument {
 public:
  // Throws InputError naming the file: not a file, unreadable, or not valid TOML (with its line).
  static ScenarioDocument from_file(const std::string& path);
  // `source` labels the messages and becomes the scenario's source.
  static ScenarioDocument from_text(const std::string& text, const std::string& source);

  // VALUE parsed as a TOML value (1e6, [0.5, 0.5], "smith", true; a bare word is a string) and
  // put at the dotted KEY, creating tables on the way. Throws InputError naming "--set KEY".
  // An override that changes a kind (game.kind, protocol.kind, delays.kind, rate.policy) drops
  // the file's keys that only the old kind uses and says so in notes().
  void set(const Override& override);
  void set(const std::vector<Override>& overrides);
  // Removes dotted keys or tables (`--unset KEY`); throws InputError naming "--unset KEY" for a
  // key the document does not have.
  void unset(const std::vector<std::string>& keys);
  // One line per kind change that dropped keys of the file, for the user to read.
  const std::vector<std::string>& notes() const;

  // The scenario as written: every key's type, every kind and unknown keys are checked (throws
  // InputError naming the file, line and key), the values are not (that is check_scenario's).
  Scenario read() const;
  // read(), then require_valid(uses, limits); initial.x is then rescaled to sum to 1 exactly (it
  // was checked to within 1e-9), so that mass is conserved from the start.
  Scenario scenario(Uses uses = Uses::kEverything, const ScenarioLimits& limits = {}) const;

  // The document with its overrides as TOML text that reads back to the same scenario (numbers
  // in shortest round-trip form; keys sorted, comments and layout not kept).
  std::string to_toml() const;

  const std::string& source() const;

 private:
  struct Content;
  explicit ScenarioDocument(std::shared_ptr<const Content> content);
  std::shared_ptr<const Content> content_;
};

}  // namespace popsim
