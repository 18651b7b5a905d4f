#include "popsim/scenario/scenario.hpp"

namespace popsim {
namespace {

// delays.d[2][0] is given in the file (or on the command line) as delays.d: the indices of the
// last component go; those of a table (population[2].rate.gamma) stay.
std::string given_key(const std::string& key) {
  const auto dot = key.rfind('.');
  const auto bracket = key.find('[', dot == std::string::npos ? 0 : dot);
  return bracket == std::string::npos ? key : key.substr(0, bracket);
}

// The key as the file gave it: an alias of the key itself (a derived value), or of one of its
// enclosing tables (a population using the file's own [rate], say) with the rest kept.
std::string aliased(const std::string& key, const std::map<std::string, std::string>& aliases,
                    const std::map<std::string, long>& lines) {
  if (lines.count(key) > 0) return key;
  for (std::string scope = key;;) {
    if (const auto alias = aliases.find(scope); alias != aliases.end())
      return aliased(alias->second + key.substr(scope.size()), aliases, lines);
    const auto dot = scope.rfind('.');
    if (dot == std::string::npos) return key;
    scope.erase(dot);
  }
}

}  // namespace

InputLocation ScenarioOrigin::locate(const std::string& key) const {
  std::string base = given_key(key);
  std::string shown = key;
  if (overridden.count(base) == 0) {
    const std::string original = aliased(base, aliases, lines);
    if (original != base) {
      base = original;
      shown = original;
    }
  }
  if (overridden.count(base) > 0) return {"command line", 0, "--set " + shown};
  for (std::string scope = base;;) {
    if (const auto line = lines.find(scope); line != lines.end())
      return {file, line->second, shown};
    const auto dot = scope.rfind('.');
    if (dot == std::string::npos) return {file, 0, shown};
    scope.erase(dot);
  }
}

}  // namespace popsim
