#include "popsim/core/version.hpp"

namespace popsim {

const char* version() noexcept {
  return POPSIM_VERSION;  // defined for this file only, by CMakeLists.txt
}

}  // namespace popsim
