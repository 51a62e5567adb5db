cmake_minimum_required(VERSION 3.25)
project(railcar VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulations are long and the benchmarks mean nothing in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# -ffp-contract=off: no fused multiply-add, so that the TERM port rounds every
# product and sum as the FORTRAN listing does (bit-for-bit reproducibility).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic> -ffp-contract=off)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()

add_subdirectory(core)
add_subdirectory(components)
add_subdirectory(plugins)
add_subdirectory(tests)
add_subdirectory(bench)
