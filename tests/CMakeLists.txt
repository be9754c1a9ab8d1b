# One GoogleTest executable per library folder; tests read data from the repository (FLEET_SOURCE_DIR), the
# MovingAI benchmark files among it in data/movingai.
add_library(fleet_test_support STATIC support/TestData.cpp)
target_include_directories(fleet_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fleet_test_support PRIVATE FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fleet_test_support PUBLIC GTest::gtest)

fleet_add_test_suite(test_core DEPS core)
fleet_add_test_suite(test_policies DEPS allocation)
foreach(lib estimation planners allocation bench)
    if(TARGET ${lib} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib})
        fleet_add_test_suite(test_${lib} DEPS ${lib} core)  # planners link only core_base; their tests read maps
    endif()
endforeach()

# The `fleet` command line end to end: exit codes and error messages.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
    add_subdirectory(cli)
endif()

# Out-of-tree plugin test: installs fleet into a temporary prefix and builds examples/plugin against it.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
    add_subdirectory(plugin)
endif()

# Filter consistency from `fleet run --trace` files, checked by scripts/trace_nees.py (shares no code with the
# filter): the checker on traces of known NEES, then 20 default-scenario episodes on development seeds.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET fleet AND Python3_Interpreter_FOUND)
    set(trace_nees_args -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/trace_nees.py)
    add_test(NAME estimation_trace_nees_checker
        COMMAND ${CMAKE_COMMAND} ${trace_nees_args} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace_nees_checker
            -P ${CMAKE_CURRENT_SOURCE_DIR}/estimation/TraceNeesScript.cmake)
    add_test(NAME estimation_trace_nees_episodes
        COMMAND ${CMAKE_COMMAND} ${trace_nees_args} -DFLEET_EXE=$<TARGET_FILE:fleet> -DFIRST=1 -DLAST=20
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace_nees_episodes -P ${CMAKE_CURRENT_SOURCE_DIR}/estimation/TraceNees.cmake
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(estimation_trace_nees_checker estimation_trace_nees_episodes PROPERTIES TIMEOUT 600)
    # Closest approaches from a trace (scripts/trace_clearance.py, sharing no code with the collision checks).
    add_test(NAME trace_clearance_checker
        COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/trace_clearance.py
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace_clearance_checker
            -P ${CMAKE_CURRENT_SOURCE_DIR}/estimation/TraceClearanceScript.cmake)
elseif(TARGET fleet)
    message(WARNING "python3 not found: the trace NEES tests are not added (scripts/install-deps.sh installs it)")
endif()
