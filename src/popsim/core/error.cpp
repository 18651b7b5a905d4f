#include "popsim/core/error.hpp"

#include <fmt/format.h>

namespace popsim {
namespace {

std::string format_message(const InputLocation& where, const std::string& what) {
  std::string prefix;
  if (!where.file.empty()) prefix += where.file;
  if (where.line > 0) prefix += fmt::format(":{}", where.line);
  if (!where.key.empty())
    prefix += fmt::format("{}key '{}'", prefix.empty() ? "" : ": ", where.key);
  return prefix.empty() ? what : prefix + ": " + what;
}

}  // namespace

InputError::InputError(InputLocation where, const std::string& what)
    : std::runtime_error(format_message(where, what)), where_(std::move(where)), reason_(what) {}

void throw_first(const Violations& violations) {
  if (!violations.empty())
    throw InputError(InputLocation{"", 0, violations.front().key}, violations.front().message);
}

}  // namespace popsim
