# cmake -P script: install fleet, build the example plugin against the installed package, run it through fleet mapf.
include(${CMAKE_CURRENT_LIST_DIR}/Run.cmake)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${FLEET_BUILD_DIR} --prefix ${prefix})
foreach(header include/fleet/planners/registry/PlannerRegistry.h include/fleet/core/Grid.h include/fleet/fleet/Version.h
        lib/cmake/fleet/fleetConfig.cmake lib/cmake/fleet/fleet-core-targets.cmake
        lib/cmake/fleet/fleet-planners-targets.cmake lib/cmake/fleet/fleet-bench-targets.cmake
        share/fleet/rl/q_table_default.txt share/fleet/default.yaml bin/fleet)
    if(NOT EXISTS ${prefix}/${header})
        message(FATAL_ERROR "not installed: ${header}")
    endif()
endforeach()
# The example knows nothing of the build tree: only the installed package, and of it only the planners component
# (so neither cairo, CLI11, nlohmann_json, yaml-cpp nor FCL is looked for).
run(${CMAKE_COMMAND} -S ${FLEET_SOURCE_DIR}/examples/plugin -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/build)
set(plugin ${WORK}/build/libfleet_example_plugin.so)
if(NOT EXISTS ${plugin})
    message(FATAL_ERROR "plugin not built: ${plugin}")
endif()
file(READ ${WORK}/build/CMakeCache.txt cache)
foreach(unwanted CLI11_DIR nlohmann_json_DIR CAIRO_FOUND yaml-cpp_DIR fcl_DIR)
    if(cache MATCHES "${unwanted}")
        message(FATAL_ERROR "find_package(fleet COMPONENTS planners) looked for a package planners do not need: "
            "${unwanted} in ${WORK}/build/CMakeCache.txt")
    endif()
endforeach()
# The same example against fleet's build tree (its exported package), no install needed.
run(${CMAKE_COMMAND} -S ${FLEET_SOURCE_DIR}/examples/plugin -B ${WORK}/build-tree -Dfleet_DIR=${FLEET_BUILD_DIR}
    -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/build-tree)
if(NOT EXISTS ${WORK}/build-tree/libfleet_example_plugin.so)
    message(FATAL_ERROR "plugin not built against the build tree")
endif()
file(READ ${WORK}/build-tree/CMakeCache.txt cache)
if(NOT cache MATCHES "fleet_DIR:[A-Z]*=${FLEET_BUILD_DIR}\n")
    message(FATAL_ERROR "the build-tree plugin did not use the build tree's package")
endif()
# The installed binary reads its data from the prefix, found relative to itself: a moved prefix still works, and
# the table it loads is the moved one (a broken copy there is reported by its path).
set(moved ${WORK}/moved-prefix)
file(COPY ${prefix}/ DESTINATION ${moved})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=FLEET_DATA_DIR ${moved}/bin/fleet run --policy rl
    --json ${WORK}/installed-rl.json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed fleet cannot run the rl policy (${rc}): ${out}${err}")
endif()
file(WRITE ${moved}/share/fleet/rl/q_table_default.txt "not a table\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=FLEET_DATA_DIR ${moved}/bin/fleet run --policy rl
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "moved-prefix/share/fleet/rl/q_table_default.txt")
    message(FATAL_ERROR "the installed fleet did not read the moved prefix's table (${rc}): ${out}${err}")
endif()
set(movingai ${FLEET_SOURCE_DIR}/data/movingai)
run(${FLEET_EXE} mapf --plugin ${plugin} --planner ReversePrioritized --map ${movingai}/maps/random-32-32-20.map
    --scen ${movingai}/scen/random-32-32-20-random-1.scen --agents 10 --output ${WORK}/plan.yaml --json ${WORK}/out.json)
file(READ ${WORK}/out.json json)
string(JSON solved GET "${json}" solved)
string(JSON planner GET "${json}" planner)
if(NOT solved STREQUAL "ON" AND NOT solved STREQUAL "true")
    message(FATAL_ERROR "plugin planner did not solve: ${json}")
endif()
if(NOT planner STREQUAL "ReversePrioritized")
    message(FATAL_ERROR "wrong planner: ${json}")
endif()
file(READ ${WORK}/plan.yaml yaml)
if(NOT yaml MATCHES "schedule:" OR NOT yaml MATCHES "agent9:")
    message(FATAL_ERROR "schedule YAML incomplete")
endif()
# The plugin is benchmarked by name too.
run(${FLEET_EXE} mapf-bench --plugin ${plugin} --planner ReversePrioritized --map ${movingai}/maps/empty-8-8.map
    --scen ${movingai}/scen/empty-8-8-even-10.scen --agents 4 --runs 2 --time-limit 5 --output-dir ${WORK})
if(NOT EXISTS ${WORK}/empty-8-8-even-10.log)
    message(FATAL_ERROR "no benchmark log for the plugin")
endif()
# The full loop takes the plugin's planner too: a coordinated policy of cbba and ReversePrioritized.
run(${FLEET_EXE} run --plugin ${plugin} --allocator cbba --planner ReversePrioritized --json ${WORK}/run.json)
file(READ ${WORK}/run.json json)
string(JSON policy GET "${json}" policy)
if(NOT policy STREQUAL "cbba+ReversePrioritized")
    message(FATAL_ERROR "fleet run --plugin: wrong policy: ${policy}")
endif()
run(${FLEET_EXE} bench --plugin ${plugin} --policies greedy --planner ReversePrioritized --episodes 1 --quiet)
# A missing plugin is bad input: exit code 2 and a message naming --plugin.
execute_process(COMMAND ${FLEET_EXE} mapf --plugin ${WORK}/missing.so --map ${movingai}/maps/empty-8-8.map
    --scen ${movingai}/scen/empty-8-8-even-10.scen --agents 2 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--plugin")
    message(FATAL_ERROR "missing plugin: expected exit 2 naming --plugin, got ${rc}: ${err}")
endif()
message(STATUS "plugin installed, built against the package, loaded and run")
