#include "core/Unicycle.h"

#include <algorithm>
#include <cmath>

namespace fleet
{
    Control saturate(const Control &u, const RobotLimits &limits)
    {
        return {std::clamp(u.v, -limits.vMax, limits.vMax), std::clamp(u.omega, -limits.omegaMax, limits.omegaMax)};
    }

    Pose integrate(const Pose &p, const Control &u, double dt)
    {
        return {p.x + u.v * std::cos(p.theta) * dt, p.y + u.v * std::sin(p.theta) * dt,
                wrapAngle(p.theta + u.omega * dt)};
    }

    Control steerTowards(const Pose &pose, const Vec2 &w, const ControllerGains &gains, const RobotLimits &limits)
    {
        const double dx = w.x - pose.x, dy = w.y - pose.y;
        const double dist = std::hypot(dx, dy);
        const double alpha = wrapAngle(std::atan2(dy, dx) - pose.theta);
        double v = gains.kV * dist;
        if (gains.headingScaling)
            v *= std::max(0.0, std::cos(alpha));
        return saturate({v, gains.kOmega * alpha}, limits);
    }
}  // namespace fleet
