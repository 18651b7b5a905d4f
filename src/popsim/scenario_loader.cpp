// TEMPORARY: replaced by the real toml++ loader in the next commit.
#include "popsim/core/error.hpp"
#include "popsim/io/scenario.hpp"

namespace popsim {
Scenario parse_scenario(const std::string&, const std::string& source,
                        const std::vector<Override>&) {
  throw InputError(InputLocation{source, 0, ""}, "scenario loader not built yet");
}
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  return parse_scenario("", path, overrides);
}
}  // namespace popsim
