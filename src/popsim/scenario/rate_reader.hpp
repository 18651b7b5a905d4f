// Reading a [rate] table: shared by the scenario loader and by tune-bench, whose bench files
// hold [rate] tables of their own (so their messages name the bench file's lines). Private to
// the scenario layer.
#pragma once

#include "popsim/model/rate/rate_spec.hpp"
#include "toml_section.hpp"

namespace popsim::detail {

// The policy named by `policy` with every key of its spec (types only: ranges and consistency
// are check_scenario's); an unknown policy, and keys that are not the policy's, are errors.
RateSpec read_rate_section(TomlSection s);

}  // namespace popsim::detail
