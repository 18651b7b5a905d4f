// Which keys of a section belong to which kind: the parameters of each protocol, delay model,
// game and rate policy. An override that changes a kind drops the file's keys that only the old
// kind uses (overrides.cpp), so that `--set protocol.kind=logit` works on a file that sets
// protocol.rho. Private to the scenario loader.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace popsim::detail {

// Whether `key` chooses a kind in `section` (the table's path without indices): "kind" of game,
// protocol and delays, "policy" of rate, and "law" of delays and of each [[delays.pair]]
// ("delays.pair").
bool chooses_kind(const std::string& section, const std::string& key);

// The kind a section has when its kind key is absent (the reader's default); "" when the key is
// required (game).
std::string default_kind(const std::string& section, const std::string& key);

// The keys of `section` that kind `kind` (of kind key `key`) reads, besides the kind key;
// nullopt when there is no such kind.
std::optional<std::vector<std::string>> keys_of_kind(const std::string& section,
                                                     const std::string& key,
                                                     const std::string& kind);

}  // namespace popsim::detail
