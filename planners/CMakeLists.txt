# OMPL state spaces and planner plugins, the planner registry and plugin loading.
file(GLOB_RECURSE planners_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(planners_sources)
    fleet_add_library(planners DEPS core ompl::ompl Boost::boost ${CMAKE_DL_LIBS})
endif()
