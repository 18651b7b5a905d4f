#include "overrides.hpp"

#include <fmt/format.h>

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

void apply_overrides(toml::table& table, const std::vector<Override>& overrides,
                     std::set<std::string>& overridden) {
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
    node->insert_or_assign(parts.back(), *value.node());
    overridden.insert(o.key);
  }
}

}  // namespace popsim::detail
