# LiDAR ray casting and beam model, GPS model, EKF and its LiDAR fusion modes.
file(GLOB_RECURSE estimation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(estimation_sources)
    fleet_add_library(estimation DEPS core Eigen3::Eigen)
endif()
