# The scenario fuzzer (POPSIM_FUZZ=ON, clang): the target, a ctest that fuzzes for a bounded
# time from the seed corpus, and a ctest that replays every seed and past finding once.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(scenario_fuzz PRIVATE popsim::popsim fmt::fmt popsim_warnings)

set(POPSIM_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz_scenario ctest fuzzes")
# Seeds, read only: the paper's scenarios, variants of every kind, the malformed scenarios of
# tests/bad_inputs and the inputs of past findings (regressions/). The fuzzing ctest starts from
# these alone: libFuzzer runs every seed before it fuzzes, and the 993 inputs of the one-hour
# campaign (campaign/, README.md) would take most of a short fuzzing budget under the
# sanitizers. The replay ctest runs the seeds and the campaign corpus once.
set(seeds ${PROJECT_SOURCE_DIR}/tools/scenarios/paper ${CMAKE_CURRENT_SOURCE_DIR}/corpus
          ${PROJECT_SOURCE_DIR}/tests/bad_inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
add_test(NAME fuzz_scenario
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:scenario_fuzz>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict ${POPSIM_FUZZ_SECONDS}
                 ${CMAKE_CURRENT_BINARY_DIR}/findings ${seeds})
math(EXPR fuzz_timeout "${POPSIM_FUZZ_SECONDS} + 300")
# COST: the two longest tests of a sanitizer run start first (tests/CMakeLists.txt says why).
set_tests_properties(fuzz_scenario PROPERTIES TIMEOUT ${fuzz_timeout} COST 100)
add_test(NAME fuzz_replay_seeds COMMAND scenario_fuzz -runs=0 ${seeds}
                                        ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
set_tests_properties(fuzz_replay_seeds PROPERTIES TIMEOUT 600 COST 100)
