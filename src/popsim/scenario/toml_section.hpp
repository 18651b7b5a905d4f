// Reading one TOML table of a scenario with the checks every key needs: its type, its range,
// and afterwards that no key was left unread (a typo must never fall back to a default).
// Private to the scenario loader.
#pragma once

#include <toml++/toml.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "popsim/core/error.hpp"
#include "popsim/core/types.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::detail {

// The 1-based line of every key and table of a parsed file, by dotted path ("game.a";
// "games[1].file" inside an array of tables). toml++ does not copy source positions with a
// table, and a document is copied when it is overridden: the lines are taken once, at parsing.
using KeyLines = std::map<std::string, long>;
KeyLines key_lines(const toml::table& table);

// Shared by the sections of one file: its name, the keys set on the command line, the lines of
// the parsed file and, when the file is a scenario, the origin that records the line of every
// key read.
struct TomlSource {
  std::string file;
  std::set<std::string> overridden;  // dotted keys given with --set
  ScenarioOrigin* origin = nullptr;
  const KeyLines* lines = nullptr;

  // The line of `node` at `dotted`: its own source position when it has one, else the file's.
  long line_of(const std::string& dotted, const toml::node* node) const;
};

// A TOML integer, or a float that is a whole number below 9e15 in magnitude (1e6 is a float in
// TOML; a user writing it means an integer); nullopt for anything else.
std::optional<long long> whole_number(const toml::node& node);

class TomlSection {
 public:
  // `table` may be null (section absent: every key takes its default).
  TomlSection(const toml::table* table, std::string prefix, const TomlSource& source);

  bool present() const { return table_ != nullptr; }
  const std::string& prefix() const { return prefix_; }
  const toml::table* table() const { return table_; }
  // The value at `key` is an array whose first element is an array (a matrix, not a vector).
  bool holds_rows(const std::string& key) const;
  // Marks `key` as read without reading it (a key another reader handles).
  void claim(const std::string& key) { read_.insert(key); }
  bool has(const std::string& key) const;

  double number(const std::string& key, double fallback);
  std::optional<double> optional_number(const std::string& key);
  long long integer(const std::string& key, long long fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::optional<std::string> optional_string(const std::string& key);
  // Arrays of numbers; the sizes are checked by the caller against the game's n.
  std::optional<Vector> vector(const std::string& key);
  std::optional<Matrix> matrix(const std::string& key);
  std::optional<std::vector<long long>> integers(const std::string& key);

  // A number checked on reading, for the parameters that only the file has (rps's a and b, a
  // delay scale, a bench's thresholds): failures name the key with the rule.
  double positive(const std::string& key, double fallback);
  double non_negative(const std::string& key, double fallback);
  std::optional<double> optional_positive(const std::string& key);
  // fail(key, what) unless ok.
  void require(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) fail(key, what);
  }

  // Sub-table, e.g. [game] inside the root.
  TomlSection section(const std::string& key);
  // The tables of an array of tables ([[delays.pair]], or pair = [{...}, ...]), each with the
  // prefix key[k] (1-based); none when the key is absent.
  std::vector<TomlSection> tables(const std::string& key);
  // The file the section was read from ("" for a text without one).
  const std::string& file() const { return source_.file; }

  // Throws for the first key of the table that was never read.
  void reject_unread(const std::string& allowed_hint) const;

  InputLocation where(const std::string& key) const;
  InputLocation where() const;  // the section itself
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const toml::node* lookup(const std::string& key);
  std::string dotted(const std::string& key) const;
  double as_number(const toml::node& node, const std::string& key) const;

  const toml::table* table_;
  std::string prefix_;
  const TomlSource& source_;
  std::set<std::string> read_;
};

}  // namespace popsim::detail
