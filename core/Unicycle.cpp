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

    Control steerTowards(const Pose &pose, const Vec2 &w, const Vec2 &speedTarget, const ControllerGains &gains,
                         const RobotLimits &limits)
    {
        const double alpha = wrapAngle(std::atan2(w.y - pose.y, w.x - pose.x) - pose.theta);
        double v = gains.kV * std::hypot(speedTarget.x - pose.x, speedTarget.y - pose.y);
        if (gains.headingScaling)
            v *= std::max(0.0, std::cos(alpha));
        if (std::abs(alpha) > gains.headingGate)
            v = 0.0;
        return saturate({v, gains.kOmega * alpha}, limits);
    }

    Vec2 lineAim(const Vec2 &from, const Vec2 &to, const Pose &pose, double lookahead)
    {
        const double dx = to.x - from.x, dy = to.y - from.y;
        const double length = std::hypot(dx, dy);
        if (lookahead <= 0.0 || length <= 0.0)
            return to;
        const double ux = dx / length, uy = dy / length;
        const double along = std::max(0.0, (pose.x - from.x) * ux + (pose.y - from.y) * uy) + lookahead;
        if (along >= length)
            return to;
        return {from.x + along * ux, from.y + along * uy};
    }

    double positionStd(const Eigen::Matrix3d &covariance)
    {
        const double a = covariance(0, 0), b = covariance(0, 1), d = covariance(1, 1);
        const double largest = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
        return std::sqrt(std::max(0.0, largest));
    }

    bool separationAllows(const Belief &mover, const Vec2 &next, const Belief &other, double deltaMin, double sigmas)
    {
        const double ox = other.mean.x(), oy = other.mean.y();
        const double dx = next.x - ox, dy = next.y - oy;
        const double d = std::hypot(dx, dy);
        const double now = std::hypot(mover.mean.x() - ox, mover.mean.y() - oy);
        if (d >= now)
            return true;
        if (d <= 0.0)
            return false;
        const Eigen::Vector2d u(dx / d, dy / d);
        const Eigen::Matrix2d relative =
            mover.covariance.topLeftCorner<2, 2>() + other.covariance.topLeftCorner<2, 2>();
        const double sigma = std::sqrt(std::max(0.0, u.dot(relative * u)));
        return d - sigmas * sigma >= deltaMin;
    }
}  // namespace fleet
