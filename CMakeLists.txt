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
# In the cache, so that a later reconfiguration of the same build folder without CI=true (a
# CMakeLists.txt edit, `cmake --build` re-running cmake) keeps -Werror instead of dropping it.
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(POPSIM_WERROR ON CACHE BOOL "Treat warnings as errors (on when CI=true)" FORCE)
endif()
# Reliability builds (CMakePresets.json: asan, fuzz). Sanitizers apply to every target.
set(POPSIM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(POPSIM_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(POPSIM_MPI "Distribute ensembles over MPI ranks (OpenMPI: tools/setup --mpi)" OFF)
# The Python module (src/python/CMakeLists.txt): AUTO builds it when pybind11 is installed
# (tools/setup installs it) and the build is not sanitized.
set(POPSIM_PYTHON AUTO CACHE STRING "Build the Python module popsim: AUTO, ON or OFF")
set_property(CACHE POPSIM_PYTHON PROPERTY STRINGS AUTO ON OFF)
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
include(cmake/Optimisation.cmake)  # opt-in -march=native, LTO
include(GNUInstallDirs)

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
if(POPSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# One static library per layer (docs/architecture.md), src/popsim/<layer>/*.cpp, each linking
# only what it uses: PUBLIC where its public headers need it, PRIVATE otherwise. The include
# order between layers is checked by the ctest `layers` (tools/check_layers.py).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the layers also go into the Python module
# Binaries find their shared libraries through the system's paths, or through the link
# directories outside them (an MPI in its own prefix), written in as they are. CMake's own
# build RPATH ends in an empty entry, which the loader reads as the working directory: at every
# start of an MPI build it tried about 200 paths there (tls/, haswell/, ... for each library).
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
function(popsim_layer name)
  cmake_parse_arguments(LAYER "" "" "PUBLIC;PRIVATE;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/popsim/${name}/*.cpp)
  foreach(pattern ${LAYER_EXCLUDE})
    list(FILTER sources EXCLUDE REGEX "${pattern}")
  endforeach()
  add_library(popsim_${name} STATIC ${sources})
  add_library(popsim::${name} ALIAS popsim_${name})
  target_include_directories(popsim_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
  target_link_libraries(popsim_${name} PUBLIC ${LAYER_PUBLIC}
                        PRIVATE ${LAYER_PRIVATE} $<BUILD_INTERFACE:popsim_warnings>)
  set_target_properties(popsim_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY POPSIM_LAYERS popsim_${name})
endfunction()

popsim_layer(core PUBLIC Eigen3::Eigen Boost::headers PRIVATE fmt::fmt)
target_compile_definitions(popsim_core PRIVATE POPSIM_VERSION="${PROJECT_VERSION}")
popsim_layer(model PUBLIC popsim::core PRIVATE fmt::fmt)
popsim_layer(analysis PUBLIC popsim::model PRIVATE fmt::fmt)
popsim_layer(meanfield PUBLIC popsim::analysis PRIVATE fmt::fmt)
popsim_layer(agents PUBLIC popsim::analysis PRIVATE fmt::fmt)
# One implementation of include/popsim/ensemble/distributed.hpp: MPI ranks, or this process.
# With MPI, the library and the program do not link OpenMPI: its calls are in the module
# popsim_mpi.so (src/mpi_module/), which the program opens only when started by mpirun or srun
# (src/popsim/ensemble/mpi_calls.hpp), so that its other starts do not load OpenMPI's libraries.
if(POPSIM_MPI)
  popsim_layer(ensemble PUBLIC popsim::agents TBB::tbb nlohmann_json::nlohmann_json
               PRIVATE fmt::fmt ${CMAKE_DL_LIBS} EXCLUDE "/distributed_serial\\.cpp$")
  # Where the module is, from the program's folder (installed: PREFIX/bin to PREFIX/lib/popsim)
  # and as installed; the loader also looks beside the program (a build folder).
  set(POPSIM_MPI_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/popsim)
  file(RELATIVE_PATH module_from_bindir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${POPSIM_MPI_MODULE_DIR}/popsim_mpi.so)
  set_source_files_properties(
    ${PROJECT_SOURCE_DIR}/src/popsim/ensemble/mpi_module_loader.cpp TARGET_DIRECTORY popsim_ensemble
    PROPERTIES COMPILE_DEFINITIONS
    "POPSIM_MPI_MODULE_FROM_BINDIR=\"${module_from_bindir}\";POPSIM_MPI_MODULE_INSTALLED=\"${CMAKE_INSTALL_PREFIX}/${POPSIM_MPI_MODULE_DIR}/popsim_mpi.so\"")
  add_library(popsim_mpi MODULE ${PROJECT_SOURCE_DIR}/src/mpi_module/popsim_mpi.cpp)
  set_target_properties(popsim_mpi PROPERTIES PREFIX "" OUTPUT_NAME popsim_mpi
                                              LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                              CXX_VISIBILITY_PRESET hidden)
  target_include_directories(popsim_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src/popsim/ensemble)
  # MPI's C interface only: without OpenMPI's C++ bindings (deprecated), so without libmpi_cxx.
  target_compile_definitions(popsim_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_options(popsim_mpi PRIVATE -Wl,--as-needed)
  target_link_libraries(popsim_mpi PRIVATE MPI::MPI_CXX popsim_warnings)
else()
  popsim_layer(ensemble PUBLIC popsim::agents TBB::tbb nlohmann_json::nlohmann_json
               PRIVATE fmt::fmt EXCLUDE "/distributed_mpi\\.cpp$" "/mpi_module_loader\\.cpp$")
endif()
# TSan cannot see oneTBB's synchronization: its builds run the parallel loops on std::threads
# (include/popsim/ensemble/thread_pool.hpp).
if(POPSIM_SANITIZE MATCHES "thread")
  target_compile_definitions(popsim_ensemble PRIVATE POPSIM_STD_THREADS)
endif()
popsim_layer(validate PUBLIC popsim::ensemble popsim::meanfield PRIVATE fmt::fmt)
popsim_layer(control PUBLIC popsim::meanfield PRIVATE fmt::fmt)
popsim_layer(tuning PUBLIC popsim::validate popsim::control PRIVATE fmt::fmt)
popsim_layer(scenario PUBLIC popsim::tuning PRIVATE fmt::fmt PkgConfig::TOMLPP)
popsim_layer(io PUBLIC popsim::scenario nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
# Everything at once, for programs built on the library (tests, benchmarks, the Python module).
add_library(popsim_library INTERFACE)
add_library(popsim::popsim ALIAS popsim_library)
target_link_libraries(popsim_library INTERFACE popsim::io)
set_target_properties(popsim_library PROPERTIES EXPORT_NAME popsim)

file(GLOB POPSIM_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(popsim ${POPSIM_CLI_SOURCES})
target_link_libraries(popsim PRIVATE popsim::io CLI11::CLI11 fmt::fmt popsim_warnings)
if(POPSIM_MPI)
  add_dependencies(popsim popsim_mpi)  # built with the program, which opens it under mpirun
endif()

# `popsim run` and `tune-bench` draw figures with the plotting scripts, which they look for next
# to the program: PREFIX/share/popsim/ when installed, build/share/popsim/ (links to the source
# tree) in a build folder.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/popsim)
foreach(folder tools python)
  if(NOT EXISTS ${PROJECT_BINARY_DIR}/share/popsim/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${PROJECT_BINARY_DIR}/share/popsim/${folder}
         SYMBOLIC)
  endif()
endforeach()

add_subdirectory(src/python)
get_property(POPSIM_LAYER_TARGETS GLOBAL PROPERTY POPSIM_LAYERS)
install(TARGETS popsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(POPSIM_MPI)
  install(TARGETS popsim_mpi LIBRARY DESTINATION ${POPSIM_MPI_MODULE_DIR})
endif()
install(TARGETS ${POPSIM_LAYER_TARGETS} popsim_library EXPORT popsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/popsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(PROGRAMS tools/plot.py tools/plot_tune_bench.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/popsim/tools)
install(DIRECTORY python/popsim_plot DESTINATION ${CMAKE_INSTALL_DATADIR}/popsim/python
        PATTERN __pycache__ EXCLUDE)
install(EXPORT popsimTargets NAMESPACE popsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/popsim)
configure_file(cmake/popsimConfig.cmake.in ${PROJECT_BINARY_DIR}/popsimConfig.cmake @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/popsimConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/popsim)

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
# The MPI tests run 2 ranks (tests/mpi/, outside the tests/cli glob: only in MPI builds).
if(POPSIM_MPI AND POPSIM_TESTS)
  add_test(NAME mpi_ensemble COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_ensemble.sh
                                     $<TARGET_FILE:popsim> ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_ensemble PROPERTIES TIMEOUT 600)
  add_test(NAME mpi_run COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_run.sh
                                $<TARGET_FILE:popsim> ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_run PROPERTIES TIMEOUT 600)
  add_test(NAME mpi_module COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_module.sh
                                   $<TARGET_FILE:popsim> ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_module PROPERTIES TIMEOUT 300)
endif()
