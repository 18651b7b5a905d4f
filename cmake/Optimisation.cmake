# Optional compiler settings for speed, all off by default (measured in bench/RESULTS.md,
# "Issue 18, item 5"). Included by the top-level CMakeLists.txt before any target exists, so
# that they apply to every target.
#
#   -DPOPSIM_NATIVE=ON   -march=native: code for the CPU of the building machine. For users who
#                        build on the cluster they run on. Never on in CI or for reference
#                        outputs: the binary may not run elsewhere, and another instruction set
#                        (fused multiply-add) may change the last bits of floating-point results.
#                        Measured slower on our AVX-512 machine for n = 3 (bench/RESULTS.md).
#   -DPOPSIM_LTO=ON      link-time optimisation (CMAKE_INTERPROCEDURAL_OPTIMIZATION).
#   Profile-guided optimisation is not offered: it was not measured to the end on this project
#   (bench/RESULTS.md says why).

option(POPSIM_NATIVE "Compile for this machine's CPU (-march=native; not portable)" OFF)
option(POPSIM_LTO "Link-time optimisation" OFF)

if(POPSIM_NATIVE)
  add_compile_options(-march=native)
endif()

if(POPSIM_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT popsim_ipo_supported OUTPUT popsim_ipo_error LANGUAGES CXX)
  if(NOT popsim_ipo_supported)
    message(FATAL_ERROR "POPSIM_LTO=ON: this compiler cannot optimise at link time: "
                        "${popsim_ipo_error}")
  endif()
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()
