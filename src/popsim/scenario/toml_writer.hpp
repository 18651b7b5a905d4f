// Writing a parsed TOML table back as text (ScenarioDocument::to_toml), so that it reads back
// to the same table: numbers in the shortest form that reads back as the same double (toml++'s
// own writer prints 17 digits, 0.10000000000000001), keys in the table's (sorted) order, the
// plain values of a table before its sub-tables, arrays and tables inside arrays inline.
// Private to the scenario layer.
#pragma once

#include <toml++/toml.h>

#include <string>

namespace popsim::detail {

std::string write_toml(const toml::table& table);

}  // namespace popsim::detail
