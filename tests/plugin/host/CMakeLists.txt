# A program built outside fleet against its planners component only: loads a planner plugin and solves one
# instance with it (tests/plugin/SharedPluginTest.cmake builds it against a shared-library fleet).
cmake_minimum_required(VERSION 3.16)
project(fleet_plugin_host LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(fleet 0.1 REQUIRED COMPONENTS planners)
add_executable(fleet_plugin_host PluginHost.cpp)
target_compile_options(fleet_plugin_host PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fleet_plugin_host PRIVATE fleet::planners)
