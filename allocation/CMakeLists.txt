# Who does which task (SCoBA, ratio rule, nearest, CBBA, exact oracle, Q-learning) and the coordinators
# (policies) that join allocation to planning.
file(GLOB_RECURSE allocation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(allocation_sources)
    set(allocation_deps core planners)
    if(TARGET estimation)
        list(APPEND allocation_deps estimation)
    endif()
    fleet_add_library(allocation DEPS ${allocation_deps})
    # Where the rl policy finds fleet's data, the shipped Q-table among it (fleetDataDirectory() in
    # policies/RlPolicy.cpp): share/fleet beside an installed binary, the source tree's data/ from the build tree.
    include(GNUInstallDirs)
    file(RELATIVE_PATH fleet_bindir_to_datadir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/fleet)
    set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/policies/RlPolicy.cpp APPEND PROPERTY COMPILE_DEFINITIONS
        FLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLEET_BUILD_DIR="${PROJECT_BINARY_DIR}"
        FLEET_BINDIR_TO_DATADIR="${fleet_bindir_to_datadir}"
        FLEET_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/fleet")

    # Allocators (FLEET_REGISTER_ALLOCATOR) and policies (FLEET_REGISTER_POLICY) register from the files that
    # define them; keep those files in the static library's link.
    fleet_registry_anchors(allocation FLEET_REGISTER_ALLOCATOR allocator fleet_link_builtin_allocators
        ${allocation_sources})
    fleet_registry_anchors(allocation FLEET_REGISTER_POLICY policy fleet_link_builtin_policies ${allocation_sources})
endif()
