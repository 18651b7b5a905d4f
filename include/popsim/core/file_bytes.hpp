// Reading a whole input file (scenario, bench file, checkpoint) in one place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace popsim {

// The file's bytes, unchanged; std::nullopt when it cannot be opened or read.
std::optional<std::string> read_file_bytes(const std::filesystem::path& path);

}  // namespace popsim
