// Which keys of a section belong to which kind: the parameters of each protocol, delay model,
// game and rate policy. An override that changes a kind drops the file's keys that only the old
// kind uses (overrides.cpp), so that `--set protocol.kind=logit` works on a file that sets
// protocol.rho. Private to the scenario loader.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace popsim::detail {

// The key that chooses the kind of `section` ("kind", or "policy" for rate); nullopt for a
// section without kinds.
std::optional<std::string> kind_key(const std::string& section);

// The kind a section has when its kind key is absent (the reader's default); "" when the key is
// required (game).
std::string default_kind(const std::string& section);

// The keys of `section` that kind `kind` reads, besides the kind key; nullopt when there is no
// such kind.
std::optional<std::vector<std::string>> keys_of_kind(const std::string& section,
                                                     const std::string& kind);

}  // namespace popsim::detail
