// Whole outputs: every file is written to a temporary name in its own folder and renamed into
// place once complete, so a run killed at any moment leaves the previous file or none.
#pragma once

#include <filesystem>
#include <string_view>

namespace popsim {

// Creates missing parent folders. Throws RuntimeFailure when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace popsim
