#include "overrides.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>

#include "kind_keys.hpp"
#include "popsim/core/error.hpp"

namespace popsim::detail {
namespace {

InputLocation option(const std::string& key) {
  return {"command line", 0, "--set " + key};
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (parts.back().empty())
      throw InputError(option(key), "expected a dotted key such as agents.N");
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

InputError not_a_value(const Override& o) {
  return InputError(option(o.key), fmt::format("'{}' is not a TOML value", o.value));
}

// VALUE as TOML (1e6, [0.5, 0.5], "smith", true); a bare word that is not TOML is a string.
toml::node_view<toml::node> parse_value(toml::table& holder, const Override& o) {
  try {
    holder = toml::parse("value = " + o.value);
    // "1\nother = 2" parses, but is not one value.
    if (holder.size() != 1) throw not_a_value(o);
  } catch (const toml::parse_error&) {
    const bool bare_word =
        !o.value.empty() && o.value.find_first_of("[]{}\"'=,#\n") == std::string::npos;
    if (!bare_word) throw not_a_value(o);
    holder = toml::table{{"value", o.value}};
  }
  return holder["value"];
}

// "file:line" of a key of the file, or the file alone when its line is not known.
std::string where_in_file(const OverrideLog& log, const std::string& dotted) {
  if (log.lines != nullptr)
    if (const auto found = log.lines->find(dotted); found != log.lines->end())
      return fmt::format("{}:{}", log.file, found->second);
  return log.file;
}

// The string value of a kind key, or nullopt when it is something else.
std::optional<std::string> kind_text(const toml::node* node) {
  if (node == nullptr) return std::nullopt;
  if (const auto* text = node->as_string()) return text->get();
  return std::nullopt;
}

// The path of the table holding key parts[last], indices dropped ("delays.pair" for
// delays.pair[2].law).
std::string section_of(const std::vector<std::string>& parts) {
  std::string section;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string part = parts[k].substr(0, parts[k].find('['));
    section += (k == 0 ? "" : ".") + part;
  }
  return section;
}

// When `o` changes the kind of its section, removes the keys of the file that only the old
// kind reads and records a note; keys given on the command line stay (they are the user's to
// get right).
void drop_keys_of_old_kind(toml::table* table, const Override& o,
                           const std::vector<std::string>& parts, const toml::node& value,
                           OverrideLog& log) {
  const std::string section = section_of(parts);
  const std::string& key = parts.back();
  if (parts.size() < 2 || !chooses_kind(section, key)) return;
  const std::optional<std::string> new_kind = kind_text(&value);
  const std::string old_kind =
      kind_text(table != nullptr ? table->get(key) : nullptr).value_or(default_kind(section, key));
  if (table == nullptr || !new_kind || *new_kind == old_kind) return;
  const auto old_keys = keys_of_kind(section, key, old_kind);
  const auto new_keys = keys_of_kind(section, key, *new_kind);
  if (!old_keys || !new_keys) return;  // an unknown kind: the reader will say so
  const std::string prefix = o.key.substr(0, o.key.size() - key.size());  // "delays.pair[2]."
  std::vector<std::string> dropped;
  for (const std::string& old_key : *old_keys) {
    const std::string dotted = prefix + old_key;
    const toml::node* node = table->get(old_key);
    if (node == nullptr || log.overridden.count(dotted) > 0 ||
        std::find(new_keys->begin(), new_keys->end(), old_key) != new_keys->end())
      continue;
    dropped.push_back(fmt::format("{} ({})", dotted, where_in_file(log, dotted)));
    table->erase(old_key);
  }
  if (!dropped.empty())
    log.notes.push_back(fmt::format("{} = \"{}\" drops the file's {}, which {} does not use", o.key,
                                    *new_kind, fmt::join(dropped, ", "), *new_kind));
}

// `name[k]` (1-based, as in messages): the k-th table of the array of tables `name`.
toml::table* indexed_table(toml::table& node, const std::string& part, const std::string& key) {
  const auto bracket = part.find('[');
  const std::string name = part.substr(0, bracket);
  std::size_t index = 0;
  try {
    index = std::stoul(part.substr(bracket + 1, part.size() - bracket - 2));
  } catch (const std::exception&) {
    throw InputError(option(key),
                     fmt::format("'{}' is not a table index such as {}[1]", part, name));
  }
  toml::array* array = node[name].as_array();
  const std::size_t count = array != nullptr && array->is_array_of_tables() ? array->size() : 0;
  if (index < 1 || index > count)
    throw InputError(option(key), fmt::format("there is no {}: the scenario has {} [[{}]] table{}",
                                              part, count, name, count == 1 ? "" : "s"));
  return (*array)[index - 1].as_table();
}

}  // namespace

void apply_overrides(toml::table& table, const std::vector<Override>& overrides, OverrideLog& log) {
  for (const Override& o : overrides) {
    const std::vector<std::string> parts = split_key(o.key);
    toml::table* node = &table;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (parts[k].back() == ']' && parts[k].find('[') != std::string::npos) {
        node = indexed_table(*node, parts[k], o.key);
        continue;
      }
      auto [it, inserted] = node->emplace<toml::table>(parts[k]);
      node = it->second.as_table();
      if (node == nullptr)
        throw InputError(option(o.key),
                         fmt::format("'{}' is not a table in the scenario", parts[k]));
    }
    toml::table holder;
    auto value = parse_value(holder, o);
    drop_keys_of_old_kind(node, o, parts, *value.node(), log);
    node->insert_or_assign(parts.back(), *value.node());
    log.overridden.insert(o.key);
  }
}

void apply_unsets(toml::table& table, const std::vector<std::string>& keys) {
  for (const std::string& key : keys) {
    const InputLocation where{"command line", 0, "--unset " + key};
    std::vector<std::string> parts;
    try {
      parts = split_key(key);
    } catch (const InputError&) {
      throw InputError(where, "expected a dotted key such as protocol.rho, or a section");
    }
    toml::table* node = &table;
    for (std::size_t k = 0; node != nullptr && k + 1 < parts.size(); ++k)
      node = (*node)[parts[k]].as_table();
    if (node == nullptr || !node->contains(parts.back()))
      throw InputError(where, "the scenario has no such key (nothing to remove)");
    node->erase(parts.back());
  }
}

}  // namespace popsim::detail
