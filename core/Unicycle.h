#ifndef FLEET_CORE_UNICYCLE_
#define FLEET_CORE_UNICYCLE_

#include "core/Grid.h"
#include "core/Pose.h"
#include "core/Scenario.h"

namespace fleet
{
    /** \brief Clamps a control to the limits of eq. (7). */
    Control saturate(const Control &u, const RobotLimits &limits);

    /** \brief One explicit Euler step of the unicycle, eqs. (22)-(24); the heading is wrapped to [-pi, pi]. */
    Pose integrate(const Pose &pose, const Control &u, double dt);

    /** \brief The proportional waypoint controller of §III-F: alpha = atan2(dy, dx) - theta (wrapped),
        v = k_v |s - x| with s = \e speedTarget (the waypoint itself in the paper; the end of the straight run of
        waypoints ahead with straight-run speed), times max(0, cos alpha) with heading scaling, and 0 when |alpha|
        exceeds the heading gate; omega = k_omega alpha; then saturated. */
    Control steerTowards(const Pose &pose, const Vec2 &waypoint, const Vec2 &speedTarget, const ControllerGains &gains,
                         const RobotLimits &limits);
    inline Control steerTowards(const Pose &pose, const Vec2 &waypoint, const ControllerGains &gains,
                                const RobotLimits &limits)
    {
        return steerTowards(pose, waypoint, waypoint, gains, limits);
    }
}  // namespace fleet

#endif
