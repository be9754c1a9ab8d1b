# `cmake --install` puts the libraries, headers and a CMake package config in the prefix, so that
# find_package(fleet) gives fleet::core, fleet::planners, ... to code built outside the project
# (planner plugins in particular: see examples/plugin and docs/planners-regions.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(fleet_libraries GLOBAL PROPERTY FLEET_LIBRARIES)
if(TARGET fleet_ompl)
    # OMPL 1.5.2 has no imported target: export fleet's interface wrapper with the libraries as fleet::fleet_ompl.
    list(APPEND fleet_libraries fleet_ompl)
endif()
install(TARGETS ${fleet_libraries} EXPORT fleetTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION include/fleet)
if(TARGET fleet)
    install(TARGETS fleet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# Headers keep their repository layout under include/fleet, matching the INSTALL_INTERFACE include directory.
foreach(folder core estimation planners allocation bench)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${folder})
        install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION include/fleet/${folder}
            FILES_MATCHING PATTERN "*.h")
    endif()
endforeach()
install(DIRECTORY ${PROJECT_BINARY_DIR}/generated/ DESTINATION include/fleet FILES_MATCHING PATTERN "*.h")
install(EXPORT fleetTargets NAMESPACE fleet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fleet)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fleetConfig.cmake.in
    ${PROJECT_BINARY_DIR}/fleetConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fleet)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fleetConfig.cmake ${PROJECT_BINARY_DIR}/fleetConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fleet)
