#include "rate_reader.hpp"

#include <fmt/format.h>

#include "popsim/core/registry.hpp"
#include "toml_fields.hpp"

namespace popsim::detail {

RateSpec read_rate_section(TomlSection s) {
  const std::string policy = s.string("policy", "fixed");
  std::optional<RateSpec> rate = alternative_named<RateSpec>(policy);
  if (!rate)
    s.fail("policy",
           fmt::format("unknown policy '{}' (allowed: {})", policy, alternative_names<RateSpec>()));
  std::visit([&](auto& spec) { read_described(s, spec, "policy"); }, *rate);
  return *rate;
}

}  // namespace popsim::detail
