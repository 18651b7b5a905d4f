#include <algorithm>
#include <cctype>
#include <set>

#include "popsim/core/error.hpp"
#include "popsim/scenario/sweep.hpp"

namespace popsim {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// Splits on commas that are outside brackets and quotes; returns false when they do not
// balance.
bool split_values(const std::string& text, std::vector<std::string>& values) {
  int depth = 0;
  char quote = 0;
  std::string current;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      if (--depth < 0) return false;
    } else if (c == ',' && depth == 0) {
      values.push_back(trimmed(current));
      current.clear();
      continue;
    }
    current += c;
  }
  values.push_back(trimmed(current));
  return depth == 0 && quote == 0;
}

}  // namespace

SweepAxis parse_sweep(const std::string& text, const std::string& option) {
  const InputLocation where{"command line", 0, option};
  const auto equals = text.find('=');
  if (equals == std::string::npos || trimmed(text.substr(0, equals)).empty())
    throw InputError(
        where, "expected KEY=V1,V2,... (e.g. --sweep agents.N=1000,10000), got '" + text + "'");
  SweepAxis axis{trimmed(text.substr(0, equals)), {}};
  if (!split_values(text.substr(equals + 1), axis.values))
    throw InputError(where, "unbalanced brackets or quotes in '" + text + "'");
  std::set<std::string> seen;
  for (const std::string& value : axis.values) {
    if (value.empty())
      throw InputError(where, "empty value in '" + text + "' (values are separated by commas)");
    if (!seen.insert(value).second)
      throw InputError(where, "value '" + value + "' given twice for " + axis.key);
  }
  return axis;
}

namespace {
std::string safe_file_name(const std::string& text) {
  std::string name;
  for (char c : text) {
    if (c == '"' || c == '\'' || c == '[' || c == ']' || c == ' ' || c == '\t') continue;
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
    name += safe ? c : '_';
  }
  return name;
}
}  // namespace

std::string sweep_folder_name(const std::string& key, const std::string& value) {
  return safe_file_name(key) + "=" + safe_file_name(value);
}

std::vector<SweepPoint> expand_sweep(const std::vector<SweepAxis>& axes,
                                     const std::string& option) {
  const InputLocation where{"command line", 0, option};
  std::set<std::string> keys;
  for (const SweepAxis& axis : axes)
    if (!keys.insert(axis.key).second)
      throw InputError(where, "key '" + axis.key + "' is swept twice; give its values once");
  std::vector<SweepPoint> points{SweepPoint{}};
  for (const SweepAxis& axis : axes) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : points) {
      for (const std::string& value : axis.values) {
        SweepPoint extended = point;
        extended.overrides.push_back({axis.key, value});
        if (!extended.folder.empty()) extended.folder += '/';
        extended.folder += sweep_folder_name(axis.key, value);
        next.push_back(std::move(extended));
      }
    }
    points = std::move(next);
  }
  std::set<std::string> folders;
  for (const SweepPoint& point : points)
    if (!folders.insert(point.folder).second)
      throw InputError(where, "two sweep points would share the folder '" + point.folder +
                                  "'; give values that differ in letters or digits");
  return points;
}

}  // namespace popsim
