# OMPL state spaces and planner plugins, the planner registry and plugin loading.
file(GLOB_RECURSE planners_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(planners_sources)
    fleet_add_library(planners DEPS core_base ompl::ompl Boost::boost ${CMAKE_DL_LIBS})

    # Planners register themselves with FLEET_REGISTER_PLANNER(ident, ...) from static initialisers; keep every
    # registering file in the static library's link (PlannerRegistry::instance() calls the generated function).
    fleet_registry_anchors(planners FLEET_REGISTER_PLANNER planner fleet_link_builtin_planners ${planners_sources})
endif()
