find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE POPSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(popsim_tests ${POPSIM_TEST_SOURCES})
target_link_libraries(popsim_tests PRIVATE popsim::popsim fmt::fmt GTest::gtest_main
                      popsim_warnings)
target_compile_definitions(popsim_tests PRIVATE
  POPSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POPSIM_BINARY="$<TARGET_FILE:popsim>")
add_dependencies(popsim_tests popsim)
gtest_discover_tests(popsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Every source file must be formatted with the house style (.clang-format).
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
if(CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
endif()

# The include direction between the layers, and that its check fails on a back-edge.
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/layers_test.sh
                             ${PROJECT_SOURCE_DIR})

# Installing: the program finds its plotting scripts, and programs build against the headers and
# libraries. Not in sanitizer builds, whose libraries only link into sanitized programs.
if(NOT POPSIM_SANITIZE AND NOT POPSIM_FUZZ)
  add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
                                ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install PROPERTIES TIMEOUT 600)
endif()

# Command-line tests: shell scripts in tests/cli/, each run with the popsim binary.
file(GLOB POPSIM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${POPSIM_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:popsim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 600)
endforeach()

# The Python module's tests (tests/python/test_*.py, pytest), one ctest per file so that they run
# in parallel with the rest; test_popsim_plot.py is plot_test.sh's. They import the package
# assembled in build/python and compare with this build's popsim program.
if(TARGET popsim_python)
  file(GLOB POPSIM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  list(FILTER POPSIM_PYTHON_TESTS EXCLUDE REGEX "/test_popsim_plot\\.py$")
  foreach(script ${POPSIM_PYTHON_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${script})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;POPSIM_BINARY=$<TARGET_FILE:popsim>")
  endforeach()
endif()
