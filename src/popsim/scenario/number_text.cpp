#include "popsim/scenario/number_text.hpp"

#include <cmath>

#include <toml++/toml.h>

#include "toml_section.hpp"

namespace popsim {
namespace {

// `text` as one TOML value and nothing else ("1\nx = 2" parses, but is not a number); nullopt
// when it is not one.
std::optional<toml::table> one_value(const std::string& text) {
  if (text.find_first_of("\n\r#=") != std::string::npos) return std::nullopt;
  try {
    return toml::parse("value = " + text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<long long> parse_whole_number(const std::string& text) {
  const std::optional<toml::table> table = one_value(text);
  const toml::node* node = table ? table->get("value") : nullptr;
  return node != nullptr ? detail::whole_number(*node) : std::nullopt;
}

std::optional<double> parse_real_number(const std::string& text) {
  const std::optional<toml::table> table = one_value(text);
  const toml::node* node = table ? table->get("value") : nullptr;
  if (node == nullptr) return std::nullopt;
  double value = 0.0;
  if (const auto* f = node->as_floating_point())
    value = f->get();
  else if (const auto* i = node->as_integer())
    value = static_cast<double>(i->get());
  else
    return std::nullopt;
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

}  // namespace popsim
