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
