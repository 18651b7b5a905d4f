// The transit-time keys of a [delays] table: the law of every pair (law, shape, cv, spread,
// file), the per-pair overrides ([[delays.pair]]) and the forbidden moves. Private to the
// scenario loader (document.cpp).
#pragma once

#include "popsim/model/delays.hpp"
#include "toml_section.hpp"

namespace popsim::detail {

// The keys read_transit reads, for the unknown-key hint.
inline constexpr const char* kTransitKeys = "law, shape, cv, spread, file, forbidden, pair";

// Reads those keys into `delays` (its matrix already read, n x n). An empirical law's file is
// read here, relative to the scenario's folder; what is wrong with it fails at the key `file`.
void read_transit(TomlSection& s, Index n, Delays& delays);

}  // namespace popsim::detail
