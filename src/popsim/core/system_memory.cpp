#include "popsim/core/system_memory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace popsim {
namespace {

// The first number of a file ("max" and missing files give nothing).
std::optional<double> number_in_file(const std::string& path) {
  std::ifstream in(path);
  double value = 0.0;
  if (in >> value) return value;
  return std::nullopt;
}

std::optional<double> meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string name;
    double kib = 0.0;
    if (fields >> name >> kib && name == "MemAvailable:") return kib * 1024.0;
  }
  return std::nullopt;
}

// Room under the cgroup v2 limit of this process's group (the root of the cgroup namespace, as
// a container sees it).
std::optional<double> cgroup_room() {
  const auto limit = number_in_file("/sys/fs/cgroup/memory.max");
  const auto used = number_in_file("/sys/fs/cgroup/memory.current");
  if (!limit || !used) return std::nullopt;
  return std::max(0.0, *limit - *used);
}

std::optional<double> configured_limit() {
  const char* text = std::getenv("POPSIM_MEMORY_LIMIT");
  if (text == nullptr) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || !std::isfinite(value) || value < 0.0) return std::nullopt;
  return value;
}

}  // namespace

std::optional<std::uint64_t> available_memory_bytes() {
  std::optional<double> available;
  for (const auto& bound : {meminfo_available(), cgroup_room(), configured_limit()})
    if (bound) available = available ? std::min(*available, *bound) : *bound;
  if (!available) return std::nullopt;
  return static_cast<std::uint64_t>(std::min(*available, 1.8e19));
}

std::string byte_text(double bytes) {
  constexpr const char* kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 6) bytes /= 1000.0, ++unit;
  return unit == 0 ? fmt::format("{:.0f} bytes", bytes)
                   : fmt::format("{:.3g} {}", bytes, kUnits[unit]);
}

}  // namespace popsim
