// Reading and checking a [rate] table: shared by the scenario loader and by tune-bench, whose
// bench files hold [rate] tables of their own (so their messages name the bench file's lines).
// Private to the library.
#pragma once

#include "popsim/model/rate/rate_spec.hpp"
#include "popsim/scenario/scenario.hpp"
#include "toml_section.hpp"

namespace popsim::detail {

// Every key of the table with its type and range; unknown keys and keys of another policy are
// errors.
RateSpec read_rate_section(TomlSection s);

// Checks that need the rest of the scenario (algorithm1 needs smith; the paper's M must be
// finite; a delay-free game needs an explicit period or window), naming keys of `rate`.
void check_rate_consistency(const Scenario& scenario, TomlSection& rate);

}  // namespace popsim::detail
