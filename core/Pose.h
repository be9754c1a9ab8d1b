#ifndef FLEET_CORE_POSE_
#define FLEET_CORE_POSE_

#include <cmath>

namespace fleet
{
    /** \brief Planar pose (x, y, theta) of eq. (5), in cell units and radians. */
    struct Pose
    {
        double x{0.0};
        double y{0.0};
        double theta{0.0};
    };

    /** \brief Unicycle control (v, omega) of eq. (6). */
    struct Control
    {
        double v{0.0};
        double omega{0.0};
    };

    /** \brief An angle wrapped to [-pi, pi]. */
    inline double wrapAngle(double a)
    {
        return std::remainder(a, 2.0 * M_PI);
    }
}  // namespace fleet

#endif
