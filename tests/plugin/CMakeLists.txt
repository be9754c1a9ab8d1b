# Tests of the built `fleet` as a whole: install fleet into a temporary prefix, build examples/plugin against it
# with find_package(fleet) (and against the build tree), and run the plugin through `fleet mapf --plugin`; check
# that a `fleet mapf-bench` log converts with Debian's ompl_benchmark_statistics; and that `fleet train-rl` with
# its defaults reproduces the shipped Q-table. They need the whole project built (every installed target).
set(fleet_plugin_work ${PROJECT_BINARY_DIR}/plugin-test)
add_test(NAME plugin_install_build_run
    COMMAND ${CMAKE_COMMAND}
        -DFLEET_BUILD_DIR=${PROJECT_BINARY_DIR}
        -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DFLEET_EXE=$<TARGET_FILE:fleet>
        -DWORK=${fleet_plugin_work}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/PluginTest.cmake)
set_tests_properties(plugin_install_build_run PROPERTIES TIMEOUT 600)

# The same plugin against a shared-library fleet: a second configure of the source tree with BUILD_SHARED_LIBS=ON
# that builds and installs only core_base and planners (what a planners-only plugin needs), not the whole project.
find_program(FLEET_READELF readelf)
if(FLEET_READELF)
    add_test(NAME plugin_shared_build_run
        COMMAND ${CMAKE_COMMAND}
            -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DREADELF=${FLEET_READELF}
            -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
            -DWORK=${PROJECT_BINARY_DIR}/plugin-shared-test
            -P ${CMAKE_CURRENT_SOURCE_DIR}/SharedPluginTest.cmake)
    set_tests_properties(plugin_shared_build_run PROPERTIES TIMEOUT 1200 PROCESSORS 2)
else()
    message(WARNING "readelf not found: plugin_shared_build_run is not added (scripts/install-deps.sh installs it)")
endif()

find_program(FLEET_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
find_program(FLEET_PYTHON3 python3)
if(FLEET_OMPL_BENCHMARK_STATISTICS AND FLEET_PYTHON3)
    add_test(NAME mapf_bench_log_converts
        COMMAND ${CMAKE_COMMAND}
            -DFLEET_EXE=$<TARGET_FILE:fleet>
            -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DCONVERTER=${FLEET_OMPL_BENCHMARK_STATISTICS}
            -DPYTHON=${FLEET_PYTHON3}
            -DWORK=${PROJECT_BINARY_DIR}/mapf-bench-test
            -P ${CMAKE_CURRENT_SOURCE_DIR}/MapfBenchLogTest.cmake)
    set_tests_properties(mapf_bench_log_converts PROPERTIES TIMEOUT 300)
else()
    message(WARNING "ompl_benchmark_statistics or python3 not found: mapf_bench_log_converts is not added "
                    "(scripts/install-deps.sh installs ompl-demos and python3)")
endif()

# `fleet train-rl` with its defaults reproduces the shipped Q-table byte for byte.
add_test(NAME rl_train_defaults_reproduce_table
    COMMAND ${CMAKE_COMMAND}
        -DFLEET_EXE=$<TARGET_FILE:fleet>
        -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DWORK=${PROJECT_BINARY_DIR}/rl-table-test
        -P ${CMAKE_CURRENT_SOURCE_DIR}/RlTableTest.cmake)
set_tests_properties(rl_train_defaults_reproduce_table PROPERTIES TIMEOUT 600)
