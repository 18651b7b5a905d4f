# The consumer of an installed popsim (tests/install/install_test.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(popsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(popsim REQUIRED CONFIG)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE popsim::popsim)
