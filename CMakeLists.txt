cmake_minimum_required(VERSION 3.25)
project(creepdem VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CREEPDEM_BUILD_TESTS "Build the test suite" ON)
option(CREEPDEM_BUILD_BENCH "Build the benchmarks" ON)

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)

# Warnings for our own code only; no -march=native so results do not depend on the build machine.
add_library(creepdem_warnings INTERFACE)
target_compile_options(creepdem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

add_subdirectory(src)
add_subdirectory(apps/creepdem)
if(CREEPDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CREEPDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
