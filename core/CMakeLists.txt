# The world: grids and map I/O, inflation, generator, tasks and scenarios, travel times, region graph,
# FCL collision world, unicycle and controller, the episode loop and its metrics.
fleet_add_library(core
    DEPS Eigen3::Eigen yaml-cpp Threads::Threads
    PRIVATE_DEPS fcl)

# The default scenario is compiled in, so `fleet run` works from the binary alone.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/default.yaml)
file(READ ${PROJECT_SOURCE_DIR}/data/default.yaml FLEET_DEFAULT_SCENARIO)
configure_file(${PROJECT_SOURCE_DIR}/cmake/DefaultScenario.cpp.in ${PROJECT_BINARY_DIR}/generated/DefaultScenario.cpp @ONLY)
target_sources(core PRIVATE ${PROJECT_BINARY_DIR}/generated/DefaultScenario.cpp)
