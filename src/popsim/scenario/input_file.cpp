#include "input_file.hpp"

#include <filesystem>
#include <optional>

#include "popsim/core/error.hpp"
#include "popsim/core/file_bytes.hpp"

namespace popsim::detail {

std::string read_input_file(const std::string& path, const std::string& kind) {
  const InputLocation where{path, 0, ""};
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where, "is a directory, not a " + kind + " file (give the .toml file itself)");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(where, "no such " + kind + " file");
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) throw InputError(where, "cannot read the " + kind + " file");
  return *text;
}

}  // namespace popsim::detail
