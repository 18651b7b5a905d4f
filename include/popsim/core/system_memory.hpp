// How much memory this process may still take, so that a run that cannot fit is refused before
// it starts instead of growing until the machine gives out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace popsim {

// The bytes still available: the kernel's MemAvailable (/proc/meminfo), at most the room left
// under the cgroup's limit (memory.max - memory.current, cgroup v2) when there is one, and at
// most POPSIM_MEMORY_LIMIT (bytes, e.g. 8e9) when that is set. nullopt when none is known.
std::optional<std::uint64_t> available_memory_bytes();

// "812 MB", "8.0 TB": bytes in decimal units, for messages.
std::string byte_text(double bytes);

}  // namespace popsim
