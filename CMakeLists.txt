cmake_minimum_required(VERSION 3.16)
project(fleet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEET_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FLEET_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(FLEET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLEET_FUZZ "Build the fuzz targets (fuzz/), one per input format" OFF)
option(BUILD_SHARED_LIBS "Build fleet's libraries as shared libraries (static by default)" OFF)

if(FLEET_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/FleetDependencies.cmake)
include(cmake/FleetTargets.cmake)
include(cmake/FleetRegistry.cmake)

# Library folders, in dependency order: core <- (estimation, planners) <- allocation <- bench.
add_subdirectory(core)
add_subdirectory(estimation)
add_subdirectory(planners)
add_subdirectory(allocation)
add_subdirectory(bench)

if(FLEET_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(FLEET_FUZZ)
    add_subdirectory(fuzz)
endif()

include(cmake/FleetInstall.cmake)
