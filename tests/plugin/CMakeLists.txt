# Out-of-tree tests: install fleet into a temporary prefix, build examples/plugin against it with find_package(fleet),
# and run the plugin through `fleet mapf --plugin`; and check that a `fleet mapf-bench` log converts with Debian's
# ompl_benchmark_statistics. Both need the whole project built (every installed target).
set(fleet_plugin_work ${PROJECT_BINARY_DIR}/plugin-test)
add_test(NAME plugin_install_build_run
    COMMAND ${CMAKE_COMMAND}
        -DFLEET_BUILD_DIR=${PROJECT_BINARY_DIR}
        -DFLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DFLEET_EXE=$<TARGET_FILE:fleet>
        -DWORK=${fleet_plugin_work}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/PluginTest.cmake)
set_tests_properties(plugin_install_build_run PROPERTIES TIMEOUT 600)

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
endif()
