cmake_minimum_required(VERSION 3.25)
project(popsim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Population games with transit delays: exact agents, mean field, rate tuning")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(POPSIM_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(POPSIM_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(POPSIM_WERROR "Treat warnings as errors (on when CI=true)" OFF)
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(POPSIM_WERROR ON)
endif()
# Reliability builds (CMakePresets.json: asan, fuzz). Sanitizers apply to every target.
set(POPSIM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(POPSIM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(POPSIM_MPI "Distribute ensembles over MPI ranks (OpenMPI: tools/setup --mpi)" OFF)
if(POPSIM_SANITIZE)
  add_compile_options(-fsanitize=${POPSIM_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${POPSIM_SANITIZE})
endif()
if(POPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POPSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback in the library too
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)            # Boost.Random is header-only
find_package(TBB REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED CONFIG)

add_library(popsim_warnings INTERFACE)
target_compile_options(popsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${POPSIM_WERROR}>:-Werror>)

file(GLOB_RECURSE POPSIM_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/popsim/*.cpp)
# One implementation of include/popsim/ensemble/distributed.hpp: MPI ranks, or this process.
if(POPSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  list(FILTER POPSIM_CORE_SOURCES EXCLUDE REGEX "/distributed_serial\\.cpp$")
else()
  list(FILTER POPSIM_CORE_SOURCES EXCLUDE REGEX "/distributed_mpi\\.cpp$")
endif()
add_library(popsim_core STATIC ${POPSIM_CORE_SOURCES})
add_library(popsim::core ALIAS popsim_core)
target_include_directories(popsim_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(popsim_core PUBLIC POPSIM_VERSION="${PROJECT_VERSION}"
                           POPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(popsim_core PUBLIC Eigen3::Eigen Boost::headers TBB::tbb fmt::fmt
                      nlohmann_json::nlohmann_json PkgConfig::TOMLPP
                      PRIVATE popsim_warnings)
if(POPSIM_MPI)
  target_link_libraries(popsim_core PRIVATE MPI::MPI_CXX)
  target_compile_definitions(popsim_core PUBLIC POPSIM_MPI=1)
endif()

file(GLOB POPSIM_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(popsim ${POPSIM_CLI_SOURCES})
target_link_libraries(popsim PRIVATE popsim::core CLI11::CLI11 popsim_warnings)

if(POPSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POPSIM_BENCH)
  add_subdirectory(bench)
endif()
if(POPSIM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
# The MPI test runs 2 ranks (tests/mpi/, outside the tests/cli glob: only in MPI builds).
if(POPSIM_MPI AND POPSIM_TESTS)
  add_test(NAME mpi_ensemble COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_ensemble.sh
                                     $<TARGET_FILE:popsim> ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_ensemble PROPERTIES TIMEOUT 600)
endif()
