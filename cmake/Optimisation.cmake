# Optional compiler settings for speed, all off by default (measured in bench/RESULTS.md,
# "Issue 18, item 5"). Included by the top-level CMakeLists.txt before any target exists, so
# that they apply to every target.
#
#   -DPOPSIM_NATIVE=ON   -march=native: code for the CPU of the building machine. For users who
#                        build on the cluster they run on. Never on in CI or for reference
#                        outputs: the binary may not run elsewhere, and another instruction set
#                        (fused multiply-add) may change the last bits of floating-point results.
#   -DPOPSIM_LTO=ON      link-time optimisation (CMAKE_INTERPROCEDURAL_OPTIMIZATION).
#   -DPOPSIM_PGO=GENERATE | USE, with POPSIM_PGO_DIR: profile-guided optimisation, first an
#                        instrumented build that writes profiles into POPSIM_PGO_DIR when run,
#                        then a build that uses them. tools/build-pgo does both steps and the
#                        training run between them.

option(POPSIM_NATIVE "Compile for this machine's CPU (-march=native; not portable)" OFF)
option(POPSIM_LTO "Link-time optimisation" OFF)
set(POPSIM_PGO "" CACHE STRING "Profile-guided optimisation: empty, GENERATE or USE")
set_property(CACHE POPSIM_PGO PROPERTY STRINGS "" GENERATE USE)
set(POPSIM_PGO_DIR "${PROJECT_BINARY_DIR}/pgo-profiles" CACHE PATH
    "Where POPSIM_PGO=GENERATE writes the profiles and POPSIM_PGO=USE reads them")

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

if(NOT POPSIM_PGO STREQUAL "" AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "POPSIM_PGO needs g++ (its profile format and options); this is "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()
if(POPSIM_PGO STREQUAL "GENERATE")
  add_compile_options(-fprofile-generate=${POPSIM_PGO_DIR} -fprofile-update=atomic)
  add_link_options(-fprofile-generate=${POPSIM_PGO_DIR})
elseif(POPSIM_PGO STREQUAL "USE")
  if(NOT IS_DIRECTORY "${POPSIM_PGO_DIR}")
    message(FATAL_ERROR "POPSIM_PGO=USE: no profiles in ${POPSIM_PGO_DIR} (POPSIM_PGO_DIR); "
                        "build with POPSIM_PGO=GENERATE and run the training first "
                        "(tools/build-pgo does both)")
  endif()
  # -fprofile-partial-training: code the training did not run keeps its ordinary optimisation
  # instead of being optimised for size. -Wno-missing-profile: sources the training never
  # reached (tests, the Python module) have no profile, which is expected.
  add_compile_options(-fprofile-use=${POPSIM_PGO_DIR} -fprofile-partial-training
                      -fprofile-correction -Wno-missing-profile)
elseif(NOT POPSIM_PGO STREQUAL "")
  message(FATAL_ERROR "POPSIM_PGO must be empty, GENERATE or USE, not '${POPSIM_PGO}'")
endif()
