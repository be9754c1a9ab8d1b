#ifndef FLEET_CORE_UNICYCLE_
#define FLEET_CORE_UNICYCLE_

#include <Eigen/Core>

#include "core/Grid.h"
#include "core/Localizer.h"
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

    /** \brief The point the controller steers at on the segment from \e from to \e to (the previous waypoint and the
        next): \e lookahead ahead of the projection of \e pose onto the segment's line, or \e to itself once that
        point would lie beyond it (and always with \e lookahead 0 or a segment of no length). A robot off the line
        heads back to it at the angle atan(offset / lookahead). */
    Vec2 lineAim(const Vec2 &from, const Vec2 &to, const Pose &pose, double lookahead);

    /** \brief Above this standard deviation (cells) of its belief's position, in any direction, a robot does not
        translate: in a one-cell aisle the disc of radius 0.4 clears the shelves by 0.1 on either side, and a robot
        steering by a belief that uncertain (a GPS fix that widened the filter) drives into the shelves beside it or
        past the corner ahead of it. */
    constexpr double kMaxSteeringStd = 0.15;
    /** \brief Beside a shelf the limit is tighter across the robot's way: a robot does not translate while the
        standard deviation of its belief across the segment it drives, where it will be at the segment's end (its
        offset now plus its heading's error times the way left), exceeds the clearance between its body on the
        centre line and the shelf beside the segment (0.5 - radius) divided by kClearanceSigmas, so that, tracking
        the centre line by its belief, it keeps off the shelf unless the belief is that many standard deviations
        off (0.1 / 4 = 0.025 with the default radius 0.4). Four, like kSeparationSigmas (docs/run.md has what three
        and three and a half gave). Along the way, and in open floor where GPS alone localizes and standard deviations
        of 0.1 are common, kMaxSteeringStd still applies. */
    constexpr double kClearanceSigmas = 4.0;
    /** \brief The tighter limit is never below this (cells): a robot of a radius that leaves almost no clearance
        would otherwise wait for a belief no filter reaches (standing beside a shelf, beliefs settle at 0.01-0.02). */
    constexpr double kMinSteeringStd = 0.02;
    /** \brief Seconds a robot keeps still after its belief was last too uncertain to steer by (the filter settles
        over several GPS fixes and scans before the belief is trusted again). */
    constexpr double kSteeringSettleTime = 1.0;
    /** \brief A robot about to set out past a shelf returns to its segment's start when its believed offset from
        the segment's line leaves less than kClearanceSigmas standard deviations of its belief across the line
        within the clearance, and never for an offset below this (cells). */
    constexpr double kRecentreOffset = 0.03;
    /** \brief It sets out again once its believed offset is below this (cells). */
    constexpr double kRecentredOffset = 0.015;
    /** \brief Returning, it drives at k_v (d + this), d its distance to the start (cells): 0.03 cells per step of
        0.1 s from 0.1 away, 0.02 near the start, so that no step carries it more than kRecentredOffset past it. */
    constexpr double kRecentreSpeedMargin = 0.2;

    /** \brief Standard deviation (cells) of the belief's position along its most uncertain direction: the square
        root of the largest eigenvalue of the covariance's position block. */
    double positionStd(const Eigen::Matrix3d &covariance);

    /** \brief Standard deviations of the two beliefs' relative position by which the separation guard keeps two
        robots' means apart beyond delta_min: four, since the beliefs' tails are heavier than a Gaussian's
        (docs/run.md, "Separation guard"). */
    constexpr double kSeparationSigmas = 4.0;

    /** \brief The separation guard: may a robot whose belief is \e mover translate its mean to \e next beside a
        neighbour whose belief is \e other? Yes when, along the line between the two means after the move, their
        distance less \e sigmas standard deviations of the relative position (the sum of both position covariances
        projected on that line) is at least \e deltaMin, or when the move does not bring the means closer (a robot
        may always back away). The bodies then keep delta_min apart unless the two beliefs' errors toward each other
        add up to more than \e sigmas standard deviations, whatever the robots' offsets from their cell centres. */
    bool separationAllows(const Belief &mover, const Vec2 &next, const Belief &other, double deltaMin, double sigmas);
}  // namespace fleet

#endif
