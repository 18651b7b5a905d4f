// `--set KEY=VALUE`: puts VALUE (parsed as a TOML value; a bare word is taken as a string) at
// the dotted KEY of the parsed scenario, creating tables on the way. Private to the loader.
#pragma once

#include <toml++/toml.h>

#include <set>
#include <string>
#include <vector>

#include "popsim/scenario/scenario.hpp"

namespace popsim::detail {

void apply_overrides(toml::table& table, const std::vector<Override>& overrides,
                     std::set<std::string>& overridden);

}  // namespace popsim::detail
