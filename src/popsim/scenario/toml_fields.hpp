// The scenario reader's side of core/parameters.hpp: reading a component's described parameters
// from a TOML table (types here, ranges in check_scenario), and listing their keys for the
// "allowed here" hint of an unknown key. Private to the scenario layer.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "toml_section.hpp"

namespace popsim::detail {

// Reads each described key that is present; absent keys keep their defaults.
class TomlFields {
 public:
  explicit TomlFields(TomlSection& section) : s_(section) {}

  void positive(const char* key, double& value) { value = s_.number(key, value); }
  void at_least(const char* key, double& value, double /*low*/) { value = s_.number(key, value); }
  void between(const char* key, double& value, double /*low*/, double /*high*/,
               const char* /*rule*/) {
    value = s_.number(key, value);
  }
  void any(const char* key, double& value) { value = s_.number(key, value); }
  void optional_positive(const char* key, std::optional<double>& value) {
    if (const auto read = s_.optional_number(key)) value = read;
  }
  void optional_at_least(const char* key, std::optional<double>& value, double /*low*/) {
    optional_positive(key, value);
  }
  void pairs(const char* key, std::vector<std::pair<double, double>>& rows) {
    const auto table = s_.matrix(key);
    if (!table) return;
    if (table->cols() != 2) s_.fail(key, "rows must be [t, lambda] pairs");
    rows.clear();
    for (Index r = 0; r < table->rows(); ++r) rows.emplace_back((*table)(r, 0), (*table)(r, 1));
  }

 private:
  TomlSection& s_;
};

// ", "-separated keys of the described parameters, in order.
class KeyNames {
 public:
  template <class... Rest>
  void positive(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void at_least(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void between(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void any(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void optional_positive(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void optional_at_least(const char* key, const Rest&...) {
    add(key);
  }
  template <class... Rest>
  void pairs(const char* key, const Rest&...) {
    add(key);
  }
  const std::string& text() const { return text_; }

 private:
  void add(const char* key) { text_ += (text_.empty() ? "" : ", ") + std::string(key); }
  std::string text_;
};

// Reads the parameters of `component` from `section` and rejects any other key but `leading`
// (the key that chose the component, e.g. "kind" or "policy").
template <class Component>
void read_described(TomlSection& section, Component& component, const std::string& leading) {
  TomlFields fields(section);
  Component::describe(component, fields);
  KeyNames names;
  Component::describe(component, names);
  section.reject_unread(names.text().empty() ? leading : leading + ", " + names.text());
}

}  // namespace popsim::detail
