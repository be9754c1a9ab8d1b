# The world: grids and map I/O, inflation, generator, tasks and scenarios, travel times, region graph,
# FCL collision world, unicycle and controller, the episode loop and its metrics.
fleet_add_library(core
    DEPS Eigen3::Eigen yaml-cpp Threads::Threads
    PRIVATE_DEPS fcl)
