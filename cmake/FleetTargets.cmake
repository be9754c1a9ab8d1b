# fleet_add_library(NAME folder DEPS ...): one library per top-level folder, built from every .cpp in it
# (recursively; DIRS limits it to some sub-folders; FILES names the sources instead, EXCLUDE leaves some out), with
# the repository root as its public include directory so headers are included as "core/Grid.h",
# "planners/search/GridAStar.h", ... Static unless BUILD_SHARED_LIBS is ON.
function(fleet_add_library name)
    cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS;DIRS;FILES;EXCLUDE" ${ARGN})
    if(NOT ARG_DIRS)
        set(ARG_DIRS .)
    endif()
    set(sources)
    if(ARG_FILES)
        foreach(file ${ARG_FILES})
            list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/${file})
        endforeach()
    else()
        foreach(dir ${ARG_DIRS})
            file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
            list(APPEND sources ${found})
        endforeach()
    endif()
    foreach(file ${ARG_EXCLUDE})
        list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    endforeach()
    add_library(${name} ${sources})
    add_library(fleet::${name} ALIAS ${name})
    target_include_directories(${name} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
        $<INSTALL_INTERFACE:include/fleet>)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    # Shared: found from bin/ and lib/ of a prefix wherever it is moved (the fleet executable adds $ORIGIN/../lib).
    # No <target>_EXPORTS definition (fleet has no export macros; every symbol is visible), so a shared build
    # compiles the same commands as a static one.
    set_target_properties(${name} PROPERTIES OUTPUT_NAME fleet_${name} EXPORT_NAME ${name} INSTALL_RPATH "$ORIGIN"
        DEFINE_SYMBOL "")
    set_property(GLOBAL APPEND PROPERTY FLEET_LIBRARIES ${name})
endfunction()

# fleet_add_test_suite(NAME DEPS ...): one GoogleTest executable per tests/<folder>, every .cpp in it.
function(fleet_add_test_suite name)
    cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
    string(REPLACE "test_" "" folder ${name})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
    if(NOT sources)
        return()
    endif()
    add_executable(${name} ${sources})
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main fleet_test_support)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "FLEET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
