find_package(benchmark REQUIRED CONFIG)
file(GLOB POPSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(POPSIM_BENCH_SOURCES)
  add_executable(popsim_bench ${POPSIM_BENCH_SOURCES})
  target_link_libraries(popsim_bench PRIVATE popsim::popsim fmt::fmt benchmark::benchmark_main
                        popsim_warnings)
  target_compile_definitions(popsim_bench PRIVATE POPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
