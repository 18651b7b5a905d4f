// `--set KEY=VALUE`: puts VALUE (parsed as a TOML value; a bare word is taken as a string) at
// the dotted KEY of the parsed scenario, creating tables on the way; `--unset KEY` removes a key
// or a table. An override that changes a kind (game.kind, protocol.kind, delays.kind,
// rate.policy) also removes the file's keys that only the old kind uses, with a note, so that a
// kind can be switched (and swept) from the command line. Private to the loader.
#pragma once

#include <toml++/toml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "popsim/scenario/scenario.hpp"

namespace popsim::detail {

// What the overrides did besides setting values: the keys given on the command line, and one
// note per kind change that dropped keys of the file.
struct OverrideLog {
  std::string file;                                    // the scenario file, for the notes
  const std::map<std::string, long>* lines = nullptr;  // of the file's keys, for the notes
  std::set<std::string> overridden;                    // dotted keys given with --set
  std::vector<std::string> notes;
};

void apply_overrides(toml::table& table, const std::vector<Override>& overrides, OverrideLog& log);

// Throws InputError naming "--unset KEY" when the scenario has no such key.
void apply_unsets(toml::table& table, const std::vector<std::string>& keys);

}  // namespace popsim::detail
