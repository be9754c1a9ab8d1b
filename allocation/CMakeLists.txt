# Who does which task (SCoBA, ratio rule, nearest, CBBA, exact oracle, Q-learning) and the coordinators
# (policies) that join allocation to planning.
file(GLOB_RECURSE allocation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(allocation_sources)
    set(allocation_deps core)
    foreach(lib planners estimation)
        if(TARGET ${lib})
            list(APPEND allocation_deps ${lib})
        endif()
    endforeach()
    fleet_add_library(allocation DEPS ${allocation_deps})
endif()
