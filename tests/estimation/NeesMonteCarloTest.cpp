// Filter consistency by Monte Carlo NEES (Bar-Shalom, Li & Kirubarajan 2001, §5.4): N = 50 seeded runs of a
// unicycle that drives a loop with four turns in a room with pillars, steered by its belief; the true motion
// uses the episode's noise model (v' = v + N(0, sigma_v^2), omega' = omega + N(0, sigma_omega^2), none when
// commanded to stand still). The averaged NEES of a consistent 3-D filter lies in [2.360, 3.716] (95 %) at a
// step; GPS-only and gated must hold that on at least 90 % of the steps after a warm-up. The paper mode is
// reported, not asserted. A standing robot whose nearest walls lie just inside the LiDAR range must stay
// consistent too (gated), and so must one standing close to a shelf, in the coordinate normal to it.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/Random.h"
#include "estimation/EkfLocalizer.h"

namespace
{
    using namespace fleet::estimation;

    constexpr int kRuns = 50;
    constexpr int kSteps = 400;
    constexpr int kWarmUp = 20;
    constexpr double kDt = 0.1;
    constexpr double kBandLow = 2.360, kBandHigh = 3.716;  // chi^2(150)/50 at 2.5 % and 97.5 %

    /** An n x n room: walls on the border, nothing inside. */
    fleet::OccupancyGrid walledRoom(int n)
    {
        fleet::OccupancyGrid g(n, n);
        for (int i = 0; i < n; ++i)
        {
            g.setBlocked(i, 0, true);
            g.setBlocked(i, n - 1, true);
            g.setBlocked(0, i, true);
            g.setBlocked(n - 1, i, true);
        }
        return g;
    }

    fleet::OccupancyGrid room()
    {
        fleet::OccupancyGrid g = walledRoom(24);
        for (int y = 10; y <= 13; ++y)
            for (int x = 10; x <= 13; ++x)
                g.setBlocked(x, y, true);
        for (const auto &c : {fleet::Cell{3, 12}, fleet::Cell{20, 11}, fleet::Cell{12, 3}, fleet::Cell{11, 20},
                              fleet::Cell{3, 3}, fleet::Cell{20, 20}})
            g.setBlocked(c.x, c.y, true);
        return g;
    }

    /** walledRoom(30): from (12.8, 12.8) the two nearest walls are 11.8 cells away, just inside the LiDAR's
        12-cell range, where a true return is cut off at z_max and reads short on average. */
    fleet::OccupancyGrid emptyRoom()
    {
        return walledRoom(30);
    }

    /** walledRoom(24) with a shelf in column 12 (rows 3 .. 20), open on its left as beside a two-cell aisle. */
    fleet::OccupancyGrid shelf()
    {
        fleet::OccupancyGrid g = walledRoom(24);
        for (int y = 3; y <= 20; ++y)
            g.setBlocked(12, y, true);
        return g;
    }

    /** Where the robot is: driving the loop through room(), standing in emptyRoom() or standing beside shelf(). */
    enum class Scene
    {
        Loop,
        FarWalls,
        NearWall
    };

    /** The paper's proportional controller towards the next corner of the loop, from the belief mean. */
    struct LoopController
    {
        std::vector<fleet::Vec2> corners{{18.5, 6.5}, {18.5, 18.5}, {6.5, 18.5}, {6.5, 6.5}};
        std::size_t next{0};

        fleet::Control operator()(const fleet::Pose &belief)
        {
            fleet::Vec2 w = corners[next];
            if (std::hypot(w.x - belief.x, w.y - belief.y) < 0.5)
            {
                next = (next + 1) % corners.size();
                w = corners[next];
            }
            const double alpha = fleet::wrapAngle(std::atan2(w.y - belief.y, w.x - belief.x) - belief.theta);
            const double dist = std::hypot(w.x - belief.x, w.y - belief.y);
            return {std::min(1.0, dist) * std::max(0.0, std::cos(alpha)), std::clamp(2.5 * alpha, -2.0, 2.0)};
        }
    };

    struct Consistency
    {
        double inBand{0.0};    // fraction of steps after the warm-up inside the 95 % band
        double meanNees{0.0};  // averaged NEES over those steps
        double positionRmse{0.0};
        double belowBand{0.0};
        double aboveBand{0.0};
        double meanNeesX{0.0};  // NEES of the x coordinate alone (1 when consistent), averaged the same way
    };

    /** Scene::FarWalls: the robot stands at (12.8, 12.8) in emptyRoom() for the whole run (commanded (0, 0));
        Scene::NearWall: it stands beside shelf() at (12 - wallDistance, 12, pi/2), facing along the shelf on its
        right. */
    Consistency monteCarlo(EstimationMode mode, Scene scene = Scene::Loop, double wallDistance = 0.5)
    {
        const bool still = scene != Scene::Loop;
        const fleet::OccupancyGrid grid = scene == Scene::Loop       ? room()
                                          : scene == Scene::FarWalls ? emptyRoom()
                                                                     : shelf();
        EstimationConfig config;
        config.mode = mode;
        const fleet::ActuationNoise noise{0.03, 0.03};
        const fleet::LocalizerFactory factory = makeLocalizerFactory(config, grid, noise);
        const Eigen::Matrix3d L = config.initialCovariance.llt().matrixL();
        std::vector<double> neesSum(kSteps, 0.0);
        double squaredError = 0.0, neesX = 0.0;
        for (int run = 0; run < kRuns; ++run)
        {
            std::mt19937_64 actuation = fleet::makeRng(static_cast<std::uint64_t>(run), fleet::RandomStream::Actuation);
            std::mt19937_64 sensors = fleet::makeRng(static_cast<std::uint64_t>(run), fleet::RandomStream::Sensors);
            const fleet::Pose start = scene == Scene::Loop       ? fleet::Pose{6.5, 6.5, 0.0}
                                      : scene == Scene::FarWalls ? fleet::Pose{12.8, 12.8, 0.3}
                                                                 : fleet::Pose{12.0 - wallDistance, 12.0, M_PI / 2};
            // The truth starts at a draw from the filter's prior N(start, P0).
            const Eigen::Vector3d e0 =
                L * Eigen::Vector3d(fleet::gaussian(actuation, 1.0), fleet::gaussian(actuation, 1.0),
                                    fleet::gaussian(actuation, 1.0));
            fleet::Pose truth{start.x + e0.x(), start.y + e0.y(), fleet::wrapAngle(start.theta + e0.z())};
            const auto localizer = factory(0, start);
            LoopController controller;
            for (int step = 0; step < kSteps; ++step)
            {
                const fleet::Control u = still ? fleet::Control{} : controller(localizer->belief().pose());
                fleet::Control executed = u;
                if (u.v != 0.0 || u.omega != 0.0)
                {
                    executed.v += fleet::gaussian(actuation, noise.sigmaV);
                    executed.omega += fleet::gaussian(actuation, noise.sigmaOmega);
                }
                truth = {truth.x + executed.v * std::cos(truth.theta) * kDt,
                         truth.y + executed.v * std::sin(truth.theta) * kDt,
                         fleet::wrapAngle(truth.theta + executed.omega * kDt)};
                localizer->step(step, truth, u, kDt, sensors);
                const fleet::Belief b = localizer->belief();
                neesSum[static_cast<std::size_t>(step)] += nees(b, truth);
                if (step >= kWarmUp)
                {
                    squaredError += std::pow(truth.x - b.mean.x(), 2) + std::pow(truth.y - b.mean.y(), 2);
                    neesX += std::pow(truth.x - b.mean.x(), 2) / b.covariance(0, 0);
                }
            }
        }
        Consistency c;
        const int counted = kSteps - kWarmUp;
        for (int step = kWarmUp; step < kSteps; ++step)
        {
            const double avg = neesSum[static_cast<std::size_t>(step)] / kRuns;
            c.meanNees += avg / counted;
            c.inBand += (avg >= kBandLow && avg <= kBandHigh) ? 1.0 / counted : 0.0;
            c.belowBand += avg < kBandLow ? 1.0 / counted : 0.0;
            c.aboveBand += avg > kBandHigh ? 1.0 / counted : 0.0;
        }
        c.positionRmse = std::sqrt(squaredError / (static_cast<double>(kRuns) * counted));
        c.meanNeesX = neesX / (static_cast<double>(kRuns) * counted);
        std::printf(
            "NEES %-6s%s: %.1f %% of steps in [2.360, 3.716] (%.1f %% below, %.1f %% above), mean %.3f, "
            "x alone %.3f, position RMSE %.3f cells\n",
            modeName(mode).c_str(),
            scene == Scene::Loop       ? ""
            : scene == Scene::FarWalls ? " (standing)"
                                       : " (shelf)",
            100 * c.inBand, 100 * c.belowBand, 100 * c.aboveBand, c.meanNees, c.meanNeesX, c.positionRmse);
        return c;
    }
}  // namespace

TEST(NeesMonteCarlo, GpsOnlyFilterIsConsistent)
{
    const Consistency c = monteCarlo(EstimationMode::Gps);
    EXPECT_GE(c.inBand, 0.90);
}

TEST(NeesMonteCarlo, GatedLidarFilterIsConsistent)
{
    const Consistency gated = monteCarlo(EstimationMode::Gated);
    EXPECT_GE(gated.inBand, 0.90);
    // LiDAR fusion must also pay for itself against GPS alone.
    const Consistency gps = monteCarlo(EstimationMode::Gps);
    EXPECT_LT(gated.positionRmse, gps.positionRmse);
}

TEST(NeesMonteCarlo, PaperModeIsReported)
{
    // Reported, whatever it is: the damped gain and large R_lidar make it pessimistic by design, and fusing the
    // largest innovations picks outliers.
    const Consistency c = monteCarlo(EstimationMode::Paper);
    EXPECT_TRUE(std::isfinite(c.meanNees));
}

TEST(NeesMonteCarlo, GatedFilterStaysConsistentStandingWithWallsNearMaxRange)
{
    // Two walls 11.8 cells away: readings of N(11.8, 0.2^2) cut off at 12 average 0.058 short, and at rest the
    // same beams are fused scan after scan, so a filter that used them would converge onto that bias.
    const Consistency c = monteCarlo(EstimationMode::Gated, Scene::FarWalls);
    EXPECT_GE(c.inBand, 0.90);
}

TEST(NeesMonteCarlo, GatedFilterStaysConsistentAcrossAShelfItStandsClose)
{
    // A disc of radius 0.4 at 0.42 or 0.38 cells from a shelf (a robot about to touch it): the beams towards the
    // shelf read N(0.42, 0.2^2), a quarter of them below min_range (0.3). A filter that dropped those readings
    // would fuse the others, which read long, and be overconfident across the shelf exactly where it matters
    // (x alone 1.58 and 2.49 on these runs). At the cell centre for comparison.
    for (const double distance : {0.5, 0.42, 0.38})
    {
        const Consistency c = monteCarlo(EstimationMode::Gated, Scene::NearWall, distance);
        EXPECT_LT(c.meanNeesX, 1.3) << "at " << distance << " cells from the shelf";
    }
}
