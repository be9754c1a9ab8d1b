# The `fleet` command and what its sub-commands share (report writers, benchmark drivers).
# fleet/Version.h: the version and the source tree's commit, written now and refreshed at every build.
set(FLEET_COMMIT "" CACHE STRING "commit recorded in fleet's version when the source is not a git checkout")
set(fleet_version_args -DFLEET_VERSION=${PROJECT_VERSION} -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DFLEET_VERSION_HEADER=${PROJECT_BINARY_DIR}/generated/fleet/Version.h
    -DFLEET_VERSION_TEMPLATE=${PROJECT_SOURCE_DIR}/cmake/Version.h.in -DFLEET_COMMIT_OVERRIDE=${FLEET_COMMIT})
execute_process(COMMAND ${CMAKE_COMMAND} ${fleet_version_args} -P ${PROJECT_SOURCE_DIR}/cmake/FleetVersion.cmake)
add_custom_target(fleet_version COMMAND ${CMAKE_COMMAND} ${fleet_version_args}
    -P ${PROJECT_SOURCE_DIR}/cmake/FleetVersion.cmake BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/fleet/Version.h)

set(bench_deps core)
foreach(lib estimation planners allocation)
    if(TARGET ${lib})
        list(APPEND bench_deps ${lib})
    endif()
endforeach()

# Report writers and drivers: a library so tests can check what they write.
fleet_add_library(bench DIRS cli report DEPS ${bench_deps} nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::CAIRO
    ompl::ompl)
add_dependencies(bench fleet_version)

# The replay viewer (one self-contained HTML page) is compiled in; fleet fills in the data of each run.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/replay/viewer.html)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report/replay/viewer.html FLEET_REPLAY_VIEWER)
configure_file(${PROJECT_SOURCE_DIR}/cmake/ReplayViewer.cpp.in ${PROJECT_BINARY_DIR}/generated/ReplayViewer.cpp @ONLY)
target_sources(bench PRIVATE ${PROJECT_BINARY_DIR}/generated/ReplayViewer.cpp)

# One .cpp per sub-command in commands/, each registering itself with the command table. `mapf` is compiled once
# and linked into both `fleet` and `fleet-mapf`.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
list(REMOVE_ITEM command_sources ${CMAKE_CURRENT_SOURCE_DIR}/commands/MapfCommand.cpp)
add_library(fleet_mapf_command OBJECT commands/MapfCommand.cpp)
target_compile_options(fleet_mapf_command PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fleet_mapf_command PUBLIC bench)
add_executable(fleet main.cpp ${command_sources})
target_compile_options(fleet PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fleet PRIVATE fleet_mapf_command bench)
set_target_properties(fleet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    ENABLE_EXPORTS ON)

# `fleet-mapf`: `fleet mapf` alone. From the static libraries it takes only the object files the command uses, and
# --as-needed leaves out the shared libraries nothing of those uses (FCL, cairo and theirs), so the dynamic loader
# has a third of `fleet`'s libraries to map and relocate (docs/planners.md). Exports its symbols like `fleet`, for
# --plugin.
add_executable(fleet-mapf MapfMain.cpp)
target_compile_options(fleet-mapf PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(fleet-mapf PRIVATE fleet_mapf_command bench)
target_link_options(fleet-mapf PRIVATE -Wl,--as-needed)
set_target_properties(fleet-mapf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} ENABLE_EXPORTS ON)

if(FLEET_BUILD_BENCHMARKS)
    file(GLOB micro_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
    add_executable(fleet_microbench ${micro_sources})
    target_compile_options(fleet_microbench PRIVATE -Wall -Wextra)
    target_link_libraries(fleet_microbench PRIVATE bench benchmark::benchmark benchmark::benchmark_main)
    target_compile_definitions(fleet_microbench PRIVATE FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(fleet_microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
