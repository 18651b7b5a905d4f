// popsim's version, as the build defines it (CMake's project version).
#pragma once

namespace popsim {

// "MAJOR.MINOR.PATCH": written into every summary.json and checkpoint manifest.
const char* version() noexcept;

}  // namespace popsim
