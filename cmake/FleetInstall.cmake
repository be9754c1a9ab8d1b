# `cmake --install` puts the libraries, headers, fleet's data and a CMake package config in the prefix, so that
# find_package(fleet [COMPONENTS ...]) gives fleet::core, fleet::planners, ... to code built outside the project
# (planner plugins in particular: see examples/plugin and docs/planners-regions.md). The build tree is a package
# too: find_package(fleet) with fleet_DIR (or CMAKE_PREFIX_PATH) naming the build folder uses the libraries
# where they were built.
#
# Each library is its own component with its own targets file, so that a component pulls only the packages it
# needs (fleetConfig.cmake.in): `planners` needs core_base's and OMPL's, not yaml-cpp, FCL, cairo, CLI11 or
# nlohmann_json.
#
# Install components: one per library (its file and targets file), `fleet` (the executables fleet and fleet-mapf),
# `data` and `development` (headers and the package config), so that a part of the project can be built and
# installed alone:
#   cmake --build B --target planners && for c in core_base planners development; do
#       cmake --install B --component $c; done
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(fleet_libraries GLOBAL PROPERTY FLEET_LIBRARIES)
set(fleet_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/fleet)
foreach(lib ${fleet_libraries})
    set(targets ${lib})
    if(lib STREQUAL "planners" AND TARGET fleet_ompl)
        # OMPL 1.5.2 has no imported target: fleet's interface wrapper of its libraries travels with planners.
        list(APPEND targets fleet_ompl)
    endif()
    install(TARGETS ${targets} EXPORT fleet-${lib}-targets COMPONENT ${lib}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION include/fleet)
    install(EXPORT fleet-${lib}-targets FILE fleet-${lib}-targets.cmake NAMESPACE fleet::
        DESTINATION ${fleet_config_dir} COMPONENT ${lib})
    export(EXPORT fleet-${lib}-targets FILE ${PROJECT_BINARY_DIR}/fleet-${lib}-targets.cmake NAMESPACE fleet::)
endforeach()
if(TARGET fleet)
    # Shared libraries are found in lib/ of the prefix relative to the binary, so a moved prefix still runs.
    # fleet-mapf (`fleet mapf` alone) goes beside fleet, in the same component.
    file(RELATIVE_PATH fleet_bindir_to_libdir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
    set_target_properties(fleet fleet-mapf PROPERTIES INSTALL_RPATH "$ORIGIN/${fleet_bindir_to_libdir}")
    install(TARGETS fleet fleet-mapf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fleet)
endif()
# Headers keep their repository layout under include/fleet, matching the INSTALL_INTERFACE include directory.
foreach(folder core estimation planners allocation bench)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${folder})
        install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION include/fleet/${folder}
            COMPONENT development FILES_MATCHING PATTERN "*.h")
    endif()
endforeach()
install(DIRECTORY ${PROJECT_BINARY_DIR}/generated/ DESTINATION include/fleet COMPONENT development
    FILES_MATCHING PATTERN "*.h")
# fleet's data (the rl policy's Q-table, scenarios, MovingAI files) beside the binary: fleetDataDirectory() finds
# bin/../share/fleet, so the installed package never reads the source tree.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fleet COMPONENT data)

# The installed package: include directory relative to the prefix.
set(FLEET_CONFIG_INCLUDE_DIR include/fleet)
set(FLEET_CONFIG_COMPONENTS ${fleet_libraries})
if(BUILD_SHARED_LIBS)
    set(FLEET_CONFIG_SHARED ON)
else()
    set(FLEET_CONFIG_SHARED OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fleetConfig.cmake.in
    ${PROJECT_BINARY_DIR}/package/fleetConfig.cmake INSTALL_DESTINATION ${fleet_config_dir}
    PATH_VARS FLEET_CONFIG_INCLUDE_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/fleetConfig.cmake ${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake
    DESTINATION ${fleet_config_dir} COMPONENT development)
# The build-tree package: the targets exported above, headers in the source tree.
set(FLEET_CONFIG_INCLUDE_DIR ${PROJECT_SOURCE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fleetConfig.cmake.in ${PROJECT_BINARY_DIR}/fleetConfig.cmake
    INSTALL_DESTINATION ${PROJECT_BINARY_DIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR} PATH_VARS FLEET_CONFIG_INCLUDE_DIR)
