// The unicycle model and the proportional controller of §III-F, against analytic cases.
#include <gtest/gtest.h>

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
