// libFuzzer target: arbitrary bytes as a scenario file (see scenario_exercise.hpp for what is
// checked). Built with -DPOPSIM_FUZZ=ON (clang); run by the ctest fuzz_scenario for a bounded
// time. Any exception other than the loader's InputError escapes and is reported as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenario_exercise.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  popsim::fuzz::exercise(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
