# cmake -P script: fleet with BUILD_SHARED_LIBS=ON, of it only what the planners component needs (core_base and
# planners, installed by their install components), then examples/plugin and a host program built against that
# prefix; the host loads the plugin and solves an instance with it. Checks that the shared planners library finds
# core_base through its RUNPATH ($ORIGIN), that the plugin links libfleet_planners.so, and that neither yaml-cpp,
# FCL, cairo, CLI11 nor nlohmann_json is looked for.
include(${CMAKE_CURRENT_LIST_DIR}/Run.cmake)

function(dynamic_section file out)
    run(${READELF} -d ${file})
    set(${out} "${last_output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(build ${WORK}/fleet-shared)
set(prefix ${WORK}/prefix)
string(TIMESTAMP t0 "%s")
# Unoptimised (-O0, no debug information): this tree checks linking and loading, and compiles in a fraction of the
# time of a Release build.
run(${CMAKE_COMMAND} -S ${FLEET_SOURCE_DIR} -B ${build} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0
    -DBUILD_SHARED_LIBS=ON -DFLEET_BUILD_TESTS=OFF -DFLEET_BUILD_BENCHMARKS=OFF
    -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
run(${CMAKE_COMMAND} --build ${build} --target planners --parallel 2)
foreach(component core_base planners development)
    run(${CMAKE_COMMAND} --install ${build} --prefix ${prefix} --component ${component})
endforeach()
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
message(STATUS "shared core_base and planners configured, built and installed in ${seconds} s")
foreach(file lib/libfleet_planners.so lib/libfleet_core_base.so lib/cmake/fleet/fleetConfig.cmake
        include/fleet/planners/registry/PlannerRegistry.h)
    if(NOT EXISTS ${prefix}/${file})
        message(FATAL_ERROR "not installed: ${file}")
    endif()
endforeach()
file(GLOB unwanted ${prefix}/lib/libfleet_core.* ${prefix}/lib/libfleet_bench.* ${prefix}/bin/*)
if(unwanted)
    message(FATAL_ERROR "installed beyond the planners component: ${unwanted}")
endif()
dynamic_section(${prefix}/lib/libfleet_planners.so planners)
if(NOT planners MATCHES "NEEDED[^\n]*libfleet_core_base.so" OR NOT planners MATCHES "R(UN)?PATH[^\n]*\\[\\$ORIGIN\\]")
    message(FATAL_ERROR "libfleet_planners.so does not find libfleet_core_base.so beside itself:\n${planners}")
endif()
if(planners MATCHES "yaml-cpp|libfcl")
    message(FATAL_ERROR "libfleet_planners.so links yaml-cpp or FCL:\n${planners}")
endif()

foreach(project examples/plugin tests/plugin/host)
    string(MAKE_C_IDENTIFIER ${project} dir)
    run(${CMAKE_COMMAND} -S ${FLEET_SOURCE_DIR}/${project} -B ${WORK}/${dir} -DCMAKE_PREFIX_PATH=${prefix}
        -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0)
    run(${CMAKE_COMMAND} --build ${WORK}/${dir})
    file(READ ${WORK}/${dir}/CMakeCache.txt cache)
    foreach(package yaml-cpp_DIR fcl_DIR CLI11_DIR nlohmann_json_DIR CAIRO_FOUND)
        if(cache MATCHES "${package}")
            message(FATAL_ERROR "${project}: find_package(fleet COMPONENTS planners) looked for ${package}")
        endif()
    endforeach()
endforeach()
set(plugin ${WORK}/examples_plugin/libfleet_example_plugin.so)
dynamic_section(${plugin} needed)
if(NOT needed MATCHES "NEEDED[^\n]*libfleet_planners.so")
    message(FATAL_ERROR "the plugin does not link the shared planners library:\n${needed}")
endif()
run(${WORK}/tests_plugin_host/fleet_plugin_host ${plugin} ReversePrioritized)
if(NOT last_output MATCHES "registered: ReversePrioritized\n" OR NOT last_output MATCHES "sum of costs 14\n")
    message(FATAL_ERROR "the host did not solve with the plugin's planner:\n${last_output}")
endif()
message(STATUS "plugin built against a shared planners-only fleet and run")
