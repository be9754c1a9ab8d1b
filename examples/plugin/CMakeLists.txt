# An example planner plugin built outside fleet against its installed CMake package:
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<fleet prefix> && cmake --build build-plugin
# (or -Dfleet_DIR=<fleet build folder> to build against a build tree of fleet instead of an installed one)
#   fleet mapf --plugin build-plugin/libfleet_example_plugin.so --planner ReversePrioritized --map M --scen S --agents K
cmake_minimum_required(VERSION 3.16)
project(fleet_example_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Only the planners component: no cairo, CLI11 or nlohmann_json (fleet's report and command-line libraries),
# nor yaml-cpp or FCL (core's). The same file builds against a static or a shared-library (BUILD_SHARED_LIBS) fleet.
find_package(fleet 0.1 REQUIRED COMPONENTS planners)
add_library(fleet_example_plugin MODULE ReversePrioritized.cpp)
target_compile_options(fleet_example_plugin PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fleet_example_plugin PRIVATE fleet::planners)
