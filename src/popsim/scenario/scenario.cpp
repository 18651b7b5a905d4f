#include "popsim/scenario/scenario.hpp"

namespace popsim {

InputLocation ScenarioOrigin::locate(const std::string& key) const {
  // delays.d[2][0] is given in the file (or on the command line) as delays.d.
  std::string base = key.substr(0, key.find('['));
  std::string shown = key;
  if (lines.count(base) == 0 && overridden.count(base) == 0) {
    if (const auto alias = aliases.find(base); alias != aliases.end()) {
      base = alias->second;
      shown = alias->second;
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
