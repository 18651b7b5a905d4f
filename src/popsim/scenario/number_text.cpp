#include "popsim/scenario/number_text.hpp"

#include <toml++/toml.h>

#include "toml_section.hpp"

namespace popsim {

std::optional<long long> parse_whole_number(const std::string& text) {
  // One TOML value and nothing else: "1\nx = 2" parses, but is not a number.
  if (text.find_first_of("\n\r#=") != std::string::npos) return std::nullopt;
  try {
    const toml::table table = toml::parse("value = " + text);
    const toml::node* node = table.get("value");
    return node != nullptr ? detail::whole_number(*node) : std::nullopt;
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace popsim
