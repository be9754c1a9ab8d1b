// The unicycle model and the proportional controller of §III-F, against analytic cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/Unicycle.h"

TEST(Unicycle, IntegratesEulerStepAndWrapsHeading)
{
    const fleet::Pose p = fleet::integrate({1.0, 2.0, M_PI / 2}, {2.0, 1.0}, 0.5);
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 3.0, 1e-12);
    EXPECT_NEAR(p.theta, M_PI / 2 + 0.5, 1e-12);
    const fleet::Pose q = fleet::integrate({0, 0, 3.0}, {0.0, 1.0}, 0.5);  // 3.5 rad wraps to 3.5 - 2 pi
    EXPECT_NEAR(q.theta, 3.5 - 2 * M_PI, 1e-12);
}

TEST(Unicycle, SaturatesBothControls)
{
    fleet::RobotLimits lim;
    lim.vMax = 0.5;
    lim.omegaMax = 1.0;
    const auto u = fleet::saturate({3.0, -7.0}, lim);
    EXPECT_DOUBLE_EQ(u.v, 0.5);
    EXPECT_DOUBLE_EQ(u.omega, -1.0);
}

TEST(Controller, PointsAtTheWaypointWithProportionalGains)
{
    fleet::ControllerGains g;
    g.kV = 0.5;
    g.kOmega = 2.0;
    g.headingScaling = false;
    g.headingGate = M_PI;  // the paper's controller: no turning in place
    fleet::RobotLimits lim;
    lim.vMax = 10;
    lim.omegaMax = 10;
    // Waypoint at distance 2 straight left of a robot heading +x: alpha = +pi/2.
    const auto u = fleet::steerTowards({0, 0, 0}, {0, 2}, g, lim);
    EXPECT_NEAR(u.v, 1.0, 1e-12);
    EXPECT_NEAR(u.omega, M_PI, 1e-12);
    g.headingScaling = true;  // cos(pi/2) = 0: turn in place
    EXPECT_NEAR(fleet::steerTowards({0, 0, 0}, {0, 2}, g, lim).v, 0.0, 1e-12);
    g.headingScaling = false;
    g.headingGate = 0.5;  // alpha = 0.6 > gate: turn in place; alpha = 0.4: drive at k_v |w - x|
    EXPECT_EQ(fleet::steerTowards({0, 0, 0}, {std::cos(0.6), std::sin(0.6)}, g, lim).v, 0.0);
    EXPECT_NEAR(fleet::steerTowards({0, 0, 0}, {std::cos(0.4), std::sin(0.4)}, g, lim).v, 0.5, 1e-12);
    // The speed comes from the speed target (end of a straight run), the heading from the waypoint.
    EXPECT_NEAR(fleet::steerTowards({0, 0, 0}, {1, 0}, {4, 0}, g, lim).v, 2.0, 1e-12);
}

TEST(Controller, ReachesAWaypointBehindIt)
{
    fleet::ControllerGains g;
    fleet::RobotLimits lim;
    for (const double theta0 : {0.0, 2.0, -3.1, M_PI})
    {
        fleet::Pose p{2.5, 2.5, theta0};
        const fleet::Vec2 w{-1.5, 4.0};
        int steps = 0;
        while (std::hypot(w.x - p.x, w.y - p.y) > 0.05 && steps < 2000)
        {
            p = fleet::integrate(p, fleet::steerTowards(p, w, g, lim), 0.05);
            ++steps;
        }
        EXPECT_LT(std::hypot(w.x - p.x, w.y - p.y), 0.05) << "theta0 " << theta0;
        // Lower bound: distance / v_max, plus the time to turn through at most pi at omega_max.
        EXPECT_GE(steps * 0.05, (std::hypot(4.0, 1.5) - 0.05) / lim.vMax);
    }
}

TEST(Controller, LineAimLiesAheadOnTheSegmentUntilTheWaypointIsNear)
{
    const fleet::Vec2 a{1.0, 1.0}, b{1.0, 3.0};
    // Off the line by 0.1 at a quarter of the way: the aim is 0.5 further along the line itself.
    const fleet::Vec2 aim = fleet::lineAim(a, b, {1.1, 1.5, 0.0}, 0.5);
    EXPECT_NEAR(aim.x, 1.0, 1e-12);
    EXPECT_NEAR(aim.y, 2.0, 1e-12);
    // Behind the start the aim is measured from the start; within the lookahead of the end it is the end.
    EXPECT_NEAR(fleet::lineAim(a, b, {0.9, 0.2, 0.0}, 0.5).y, 1.5, 1e-12);
    const fleet::Vec2 end = fleet::lineAim(a, b, {1.05, 2.6, 0.0}, 0.5);
    EXPECT_EQ(end.x, b.x);
    EXPECT_EQ(end.y, b.y);
    // Lookahead 0 (the paper) and a segment of no length: the waypoint itself.
    EXPECT_EQ(fleet::lineAim(a, b, {1.1, 1.5, 0.0}, 0.0).y, b.y);
    EXPECT_EQ(fleet::lineAim(b, b, {1.1, 1.5, 0.0}, 0.5).y, b.y);
}

TEST(Controller, LineTrackingClosesAnOffsetBeforeMidSegment)
{
    // A robot that stopped 0.1 short of a corner (the waypoint tolerance) turns in place and drives one cell
    // along +y, starting 0.1 off its new line. Steering at the waypoint, a quarter of the offset is left at
    // mid-segment, where a shelf corner beside the line is passed; steering at the line 0.75 ahead (the default),
    // less than a sixth; 0.5 ahead, almost none.
    const auto offsetAtMidSegment = [](double lookahead)
    {
        fleet::ControllerGains g;
        g.lineLookahead = lookahead;
        fleet::RobotLimits lim;
        const fleet::Vec2 a{0.5, 0.5}, b{0.5, 1.5};
        fleet::Pose p{0.4, 0.5, 0.0};  // arrived along +x, 0.1 short of the corner
        double worst = 0.0;
        for (int step = 0; step < 400 && p.y < 1.0; ++step)
        {
            p = fleet::integrate(p, fleet::steerTowards(p, fleet::lineAim(a, b, p, g.lineLookahead), b, g, lim), 0.1);
            worst = std::max(worst, std::abs(p.x - 0.5));
            EXPECT_LE(worst, 0.1 + 1e-9);
        }
        EXPECT_GE(p.y, 1.0);
        return std::abs(p.x - 0.5);
    };
    EXPECT_GT(offsetAtMidSegment(0.0), 0.02);
    EXPECT_LT(offsetAtMidSegment(fleet::ControllerGains{}.lineLookahead), 0.0167);
    EXPECT_LT(offsetAtMidSegment(0.5), 0.01);
}

namespace
{
    fleet::Belief belief(double x, double y, double varX, double varY)
    {
        fleet::Belief b;
        b.mean = {x, y, 0.0};
        b.covariance = Eigen::Vector3d(varX, varY, 0.0).asDiagonal();
        return b;
    }
}  // namespace

TEST(SeparationGuard, CertainBeliefsMayCloseToDeltaMin)
{
    // Exact beliefs: the guard is the plain distance test d(next) >= delta_min.
    const fleet::Belief other = belief(1.0, 0.0, 0.0, 0.0);
    EXPECT_TRUE(fleet::separationAllows(belief(0.0, 0.0, 0, 0), {0.15, 0.0}, other, 0.8, 3.0));   // 0.85 left
    EXPECT_FALSE(fleet::separationAllows(belief(0.1, 0.0, 0, 0), {0.25, 0.0}, other, 0.8, 3.0));  // 0.75 left
}

TEST(SeparationGuard, UncertaintyAlongTheLineBetweenTheMeansWidensTheDistance)
{
    // Variance 0.005 in x for each: the relative position has variance 0.01 along x, sigma 0.1, so 3 sigma = 0.3
    // on top of delta_min 0.8: a move to distance 1.05 is held, one to 1.15 passes.
    const fleet::Belief other = belief(2.0, 0.0, 0.005, 0.0);
    EXPECT_FALSE(fleet::separationAllows(belief(0.9, 0.0, 0.005, 0.0), {0.95, 0.0}, other, 0.8, 3.0));
    EXPECT_TRUE(fleet::separationAllows(belief(0.8, 0.0, 0.005, 0.0), {0.85, 0.0}, other, 0.8, 3.0));
    // The same variances across that line (in y) do not count: the distance 1.05 passes.
    const fleet::Belief across = belief(2.0, 0.0, 0.0, 0.005);
    EXPECT_TRUE(fleet::separationAllows(belief(0.9, 0.0, 0.0, 0.005), {0.95, 0.0}, across, 0.8, 3.0));
}

TEST(SeparationGuard, PassingBesideANeighbourCountsTheLateralUncertainty)
{
    // Passing a neighbour one cell to the side (the closest approach is straight across, distance 1): with lateral
    // variance 0.002 each (relative sigma 0.063, 3 sigma 0.19) there is room; with 0.003 each (3 sigma 0.23), not.
    EXPECT_TRUE(
        fleet::separationAllows(belief(-0.05, 0.0, 0, 0.002), {0.0, 0.0}, belief(0.0, 1.0, 0, 0.002), 0.8, 3.0));
    EXPECT_FALSE(
        fleet::separationAllows(belief(-0.05, 0.0, 0, 0.003), {0.0, 0.0}, belief(0.0, 1.0, 0, 0.003), 0.8, 3.0));
}

TEST(SeparationGuard, BackingAwayIsAlwaysAllowed)
{
    // Means 0.5 apart with wide beliefs: moving apart (or round at the same distance) passes, closing in does not.
    const fleet::Belief other = belief(0.5, 0.0, 0.04, 0.04);
    const fleet::Belief mine = belief(0.0, 0.0, 0.04, 0.04);
    EXPECT_TRUE(fleet::separationAllows(mine, {-0.1, 0.0}, other, 0.8, 3.0));
    EXPECT_FALSE(fleet::separationAllows(mine, {0.05, 0.0}, other, 0.8, 3.0));
}
