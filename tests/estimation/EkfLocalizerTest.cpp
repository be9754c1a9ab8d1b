// The localizer the episode loop drives: the factory's modes, sensing schedule, determinism for a seed, and
// the truth localizer for mode off.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Random.h"
#include "estimation/EkfLocalizer.h"

namespace
{
    using namespace fleet::estimation;

    fleet::OccupancyGrid box()
    {
        fleet::OccupancyGrid g(16, 12);
        for (int x = 0; x < 16; ++x)
        {
            g.setBlocked(x, 0, true);
            g.setBlocked(x, 11, true);
        }
        for (int y = 0; y < 12; ++y)
        {
            g.setBlocked(0, y, true);
            g.setBlocked(15, y, true);
        }
        g.setBlocked(8, 6, true);
        return g;
    }

    // Drives a localizer for \e steps along a gentle arc; returns the final belief.
    fleet::Belief drive(fleet::Localizer &loc, int steps, std::uint64_t seed)
    {
        std::mt19937_64 rng = fleet::makeRng(seed, fleet::RandomStream::Sensors);
        fleet::Pose truth{4.5, 4.5, 0.2};
        for (int i = 0; i < steps; ++i)
        {
            const fleet::Control u{0.5, 0.1};
            truth = {truth.x + u.v * std::cos(truth.theta) * 0.1, truth.y + u.v * std::sin(truth.theta) * 0.1,
                     fleet::wrapAngle(truth.theta + u.omega * 0.1)};
            loc.step(i, truth, u, 0.1, rng);
        }
        return loc.belief();
    }
}  // namespace

TEST(EkfLocalizer, ModeOffSteersByTheTruth)
{
    EstimationConfig c;
    c.mode = EstimationMode::Off;
    const auto factory = makeLocalizerFactory(c, box(), {0.03, 0.03});
    const auto loc = factory(0, {4.5, 4.5, 0.2});
    std::mt19937_64 rng(1);
    loc->step(0, {5.0, 4.0, 1.0}, {0.5, 0.1}, 0.1, rng);
    EXPECT_EQ(loc->belief().mean, Eigen::Vector3d(5.0, 4.0, 1.0));
    EXPECT_TRUE(loc->belief().covariance.isZero());
}

TEST(EkfLocalizer, SensingScheduleFollowsTheMode)
{
    const fleet::OccupancyGrid g = box();
    for (EstimationMode mode :
         {EstimationMode::DeadReckoning, EstimationMode::Gps, EstimationMode::Paper, EstimationMode::Gated})
    {
        EstimationConfig c;
        c.mode = mode;
        EkfLocalizer loc({4.5, 4.5, 0.2}, c, makeSensorSuite(c, g), {0.03, 0.03});
        drive(loc, 40, 3);
        const LocalizerStats &s = loc.stats();
        EXPECT_EQ(s.gpsUpdates, mode == EstimationMode::DeadReckoning ? 0 : 4) << modeName(mode);  // steps 0,10,20,30
        const int scans = mode == EstimationMode::Paper ? 10 : mode == EstimationMode::Gated ? 20 : 0;
        EXPECT_EQ(s.lidarScans, scans) << modeName(mode);
        EXPECT_EQ(loc.lastScanEndpoints().size(), scans > 0 ? 36u : 0u);
        if (mode == EstimationMode::Paper)
        {
            EXPECT_EQ(s.beamsFused, 3L * s.lidarUpdates);
        }
        if (mode == EstimationMode::Gated)
        {
            EXPECT_GT(s.beamsFused, 2L * s.lidarUpdates);
        }
    }
}

TEST(EkfLocalizer, DeadReckoningCovarianceOnlyGrows)
{
    EstimationConfig c;
    c.mode = EstimationMode::DeadReckoning;
    EkfLocalizer loc({4.5, 4.5, 0.2}, c, makeSensorSuite(c, box()), {0.03, 0.03});
    const double before = loc.belief().covariance.trace();
    const fleet::Belief after = drive(loc, 50, 1);
    EXPECT_GT(after.covariance.trace(), before);
    EXPECT_EQ(loc.stats().gpsUpdates + loc.stats().lidarScans, 0);
}

TEST(EkfLocalizer, SameSeedSameBeliefBitForBit)
{
    EstimationConfig c;
    const auto factory = makeLocalizerFactory(c, box(), {0.03, 0.03});
    const auto a = factory(0, {4.5, 4.5, 0.2});
    const auto b = factory(1, {4.5, 4.5, 0.2});
    const fleet::Belief ba = drive(*a, 120, 9), bb = drive(*b, 120, 9);
    EXPECT_EQ(ba.mean, bb.mean);
    EXPECT_EQ(ba.covariance, bb.covariance);
    const auto c2 = factory(2, {4.5, 4.5, 0.2});
    EXPECT_NE(drive(*c2, 120, 10).mean, ba.mean);
}

TEST(EkfLocalizer, RecoversWhenTheTruthStopsUnseen)
{
    // A robot pinned at a wall (every step reverted) while commanded forward: the belief runs ahead. Recovery
    // widens P once the gate rejects most beams, so the LiDAR pulls the belief back; without it, it stays off.
    const fleet::OccupancyGrid g = box();
    auto finalError = [&](bool recovery, int &recoveries)
    {
        EstimationConfig c;
        c.recovery = recovery;
        EkfLocalizer loc({4.5, 4.5, 0.0}, c, makeSensorSuite(c, g), {0.03, 0.03});
        std::mt19937_64 rng(4);
        const fleet::Pose stuck{4.5, 4.5, 0.0};
        for (int i = 0; i < 20; ++i)
            loc.step(i, stuck, {1.0, 0.0}, 0.1, rng);  // belief moves 2 cells, truth does not
        for (int i = 20; i < 120; ++i)
            loc.step(i, stuck, {0.0, 0.0}, 0.1, rng);
        recoveries = loc.stats().recoveries;
        return std::hypot(loc.belief().mean.x() - stuck.x, loc.belief().mean.y() - stuck.y);
    };
    int with = 0, without = 0;
    const double recovered = finalError(true, with);
    const double lost = finalError(false, without);
    EXPECT_GT(with, 0);
    EXPECT_EQ(without, 0);
    EXPECT_LT(recovered, 0.2);
    EXPECT_GT(lost, 0.5);
}

TEST(EkfLocalizer, OneGpsOutlierDoesNotWidenTwoInARowDo)
{
    // GPS fixes at steps 0, 10, 20, ...; a fix drawn from a truth 5 cells from the belief has an NIS far above
    // chi^2(2) 99.9 %. One such fix is the tail of a consistent filter; two consecutive ones mean divergence.
    EstimationConfig c;
    c.mode = EstimationMode::Gps;
    const fleet::Pose start{4.5, 4.5, 0.0}, far{9.5, 4.5, 0.0};
    auto recoveries = [&](const std::vector<bool> &farAt)
    {
        EkfLocalizer loc(start, c, makeSensorSuite(c, box()), {0.03, 0.03});
        std::mt19937_64 rng(5);
        for (std::size_t k = 0; k < farAt.size(); ++k)
            loc.step(static_cast<int>(10 * k), farAt[k] ? far : start, {0.0, 0.0}, 0.1, rng);
        return loc.stats().recoveries;
    };
    EXPECT_EQ(recoveries({true}), 0);
    EXPECT_EQ(recoveries({true, false, true}), 0);
    EXPECT_EQ(recoveries({true, true}), 1);
    c.recoveryGpsFixes = 1;
    EXPECT_EQ(recoveries({true}), 1);
}
