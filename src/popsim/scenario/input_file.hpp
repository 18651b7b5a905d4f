// The bytes of a file a user named (a scenario, a bench file), or an InputError that says what is
// wrong with the name: no such file, a directory, unreadable. Private to the scenario layer.
#pragma once

#include <string>

namespace popsim::detail {

// `kind` names the file in the messages: "scenario", "bench".
std::string read_input_file(const std::string& path, const std::string& kind);

}  // namespace popsim::detail
