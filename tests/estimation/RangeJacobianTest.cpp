// The analytic range Jacobian and heading curvature from the hit face against central differences of the exact
// cast range, on random poses over real maps; and the gated fusion's checks and its weighing of outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/io/MapIO.h"
#include "estimation/LidarFusion.h"
#include "estimation/RangeJacobian.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet::estimation;

    // Distance of the hit point from the ends of its cell face.
    double faceEndDistance(const RayHit &hit, double px, double py)
    {
        const double along = hit.normalX != 0 ? py - hit.cellY : px - hit.cellX;
        return std::min(along, 1.0 - along);
    }
    // The perturbed rays of the central differences all end on the same face of the same cell.
    bool sameFaceNearby(const RayCaster &caster, const fleet::Pose &pose, const BeamPattern &pattern, int k,
                        const RayHit &hit, double delta)
    {
        for (int axis = 0; axis < 3; ++axis)
            for (const double sign : {-1.0, 1.0})
            {
                fleet::Pose p = pose;
                (axis == 0 ? p.x : axis == 1 ? p.y : p.theta) += sign * delta;
                const RayHit h = caster.castBeam(p, pattern, k);
                if (h.cellX != hit.cellX || h.cellY != hit.cellY || h.normalX != hit.normalX ||
                    h.normalY != hit.normalY)
                    return false;
            }
        return true;
    }
    // Noise-free readings: every beam reads the range cast from the true pose.
    std::vector<double> exactReadings(const RayCaster &caster, const BeamPattern &pattern, const fleet::Pose &truth)
    {
        std::vector<double> readings(static_cast<std::size_t>(pattern.size()));
        for (int k = 0; k < pattern.size(); ++k)
            readings[static_cast<std::size_t>(k)] = caster.castBeam(truth, pattern, k).range;
        return readings;
    }
}  // namespace

TEST(RangeJacobian, AnalyticMatchesNumericOnRandomPoses)
{
    int compared = 0, curved = 0;
    for (const std::string name : {"warehouse-20-40-10-2-1.map", "room-32-32-4.map", "random-32-32-10.map"})
    {
        const auto g = fleet::readMovingAiMap(fleet::test::movingAiPath("maps/" + name));
        const RayCaster caster(g, 15.0);
        const BeamPattern pattern(36);
        std::mt19937_64 rng(17);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int trial = 0; trial < 150; ++trial)
        {
            const fleet::Pose pose{u(rng) * g.width(), u(rng) * g.height(), (2 * u(rng) - 1) * M_PI};
            if (g.blocked(static_cast<int>(pose.x), static_cast<int>(pose.y)))
                continue;
            for (int k = 0; k < pattern.size(); ++k)
            {
                const RayHit hit = caster.castBeam(pose, pattern, k);
                if (!hit.hit || hit.inside || hit.corner || hit.range < 0.5)
                    continue;
                const double a = pose.theta + pattern.angle(k);
                const double dx = std::cos(a), dy = std::sin(a);
                const double nd = hit.normalX * dx + hit.normalY * dy;
                // Away from grazing incidence and from the ends of the face, a perturbation of 1e-4 keeps the
                // ray on the same face, where the range is smooth.
                if (std::abs(nd) < 0.2 || faceEndDistance(hit, pose.x + hit.range * dx, pose.y + hit.range * dy) < 0.02)
                    continue;
                if (!sameFaceNearby(caster, pose, pattern, k, hit, 1e-4))
                    continue;  // another obstacle's corner within the perturbation: the range jumps there
                if (sameFaceNearby(caster, pose, pattern, k, hit, 1e-3))
                {
                    const double curvature = rangeHeadingCurvature(hit, dx, dy);
                    const double numericCurvature = numericRangeHeadingCurvature(caster, pose, pattern, k, 1e-3);
                    ASSERT_NEAR(curvature, numericCurvature, 1e-3 * (1.0 + curvature))
                        << name << " pose (" << pose.x << ", " << pose.y << ", " << pose.theta << ") beam " << k;
                    ++curved;
                }
                const Eigen::RowVector3d analytic = analyticRangeJacobian(hit, dx, dy);
                const Eigen::RowVector3d numeric = numericRangeJacobian(caster, pose, pattern, k, 1e-4);
                ASSERT_LT((analytic - numeric).norm(), 1e-5 * (1.0 + analytic.norm()))
                    << name << " pose (" << pose.x << ", " << pose.y << ", " << pose.theta << ") beam " << k
                    << "\nanalytic " << analytic << "\nnumeric  " << numeric;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 3000);
    EXPECT_GT(curved, 3000);
}

TEST(RangeJacobian, VerticalAndHorizontalFacesHaveTheTextbookForm)
{
    // A wall at x = 10 seen along alpha: h = (10 - x) / cos(alpha), dh/dx = -1/cos, dh/dtheta = h tan.
    fleet::OccupancyGrid g(12, 12);
    for (int y = 0; y < 12; ++y)
        g.setBlocked(10, y, true);
    const RayCaster caster(g, 50.0);
    const double a = 0.3;
    const RayHit hit = caster.castAngle(4.0 + 0.2, 6.3, a);
    ASSERT_EQ(hit.normalX, -1);
    EXPECT_NEAR(hit.range, (10 - 4.2) / std::cos(a), 1e-12);
    const Eigen::RowVector3d H = analyticRangeJacobian(hit, std::cos(a), std::sin(a));
    EXPECT_NEAR(H(0), -1 / std::cos(a), 1e-12);
    EXPECT_NEAR(H(1), 0.0, 1e-15);
    EXPECT_NEAR(H(2), hit.range * std::tan(a), 1e-12);
    // A floor at y = 0 (row -1, the edge) seen going -y: horizontal face, normal (0, +1).
    const double b = -M_PI / 2 + 0.4;
    const RayHit floorHit = caster.castAngle(3.5, 2.0, b);
    ASSERT_EQ(floorHit.normalY, 1);
    const Eigen::RowVector3d Hf = analyticRangeJacobian(floorHit, std::cos(b), std::sin(b));
    EXPECT_NEAR(Hf(1), -1.0 / std::sin(b), 1e-12);                           // -n_y / (n.d), n = (0, 1)
    EXPECT_NEAR(Hf(2), -floorHit.range * std::cos(b) / std::sin(b), 1e-12);  // -h cot(b)
}

TEST(LidarFusion, FaceCornersAreDetectedOnlyWhereTheSurfaceTurns)
{
    fleet::OccupancyGrid g(10, 10);
    for (int y = 2; y <= 5; ++y)
        g.setBlocked(6, y, true);  // a wall segment x in [6, 7], y in [2, 6]
    const RayCaster caster(g, 50.0);
    // Hits on the left face (normal -1, 0) of cell (6, 3) near its top end: the wall continues in (6, 2) with
    // (5, 2) free, so the face is flat there.
    RayHit hit = caster.cast(2.5, 3.02, 1.0, 0.0);
    ASSERT_EQ(hit.cellX, 6);
    ASSERT_EQ(hit.cellY, 3);
    EXPECT_FALSE(LidarFusion::nearFaceCorner(caster, hit, 6.0, 3.02, 0.05));
    // Near the top end of cell (6, 2): the wall ends there (convex corner).
    hit = caster.cast(2.5, 2.02, 1.0, 0.0);
    ASSERT_EQ(hit.cellY, 2);
    EXPECT_TRUE(LidarFusion::nearFaceCorner(caster, hit, 6.0, 2.02, 0.05));
    EXPECT_FALSE(LidarFusion::nearFaceCorner(caster, hit, 6.0, 2.5, 0.05));
    // A concave corner: a blocked cell in front of the next face cell.
    g.setBlocked(5, 5, true);
    const RayCaster concave(g, 50.0);
    hit = concave.cast(2.5, 4.97, 1.0, 0.0);
    ASSERT_EQ(hit.cellY, 4);
    EXPECT_TRUE(LidarFusion::nearFaceCorner(concave, hit, 6.0, 4.97, 0.05));
}

TEST(LidarFusion, GatedFusionRejectsOutliersAndShrinksTheCovariance)
{
    fleet::OccupancyGrid g(20, 20);
    for (int i = 0; i < 20; ++i)
    {
        g.setBlocked(i, 0, true);
        g.setBlocked(0, i, true);
        g.setBlocked(i, 19, true);
        g.setBlocked(19, i, true);
    }
    g.setBlocked(12, 8, true);
    const RayCaster caster(g, 15.0);
    const BeamPattern pattern(36);
    const fleet::Pose truth{7.3, 9.6, 0.4};
    std::vector<double> readings = exactReadings(caster, pattern, truth);
    readings[3] = 0.9 * readings[3] - 1.0;  // a short return the Gaussian model cannot explain
    LidarFusionParams params;
    params.maxBeams = 36;
    LidarFusion fusion(params, caster, pattern);
    Ekf ekf(Eigen::Vector3d(7.35, 9.55, 0.41), Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
    const double traceBefore = ekf.covariance().trace();
    const LidarFusionReport report = fusion.fuse(ekf, readings);
    EXPECT_GE(report.gated, 1);
    EXPECT_GT(report.fused, 10);
    EXPECT_LT(ekf.covariance().trace(), 0.2 * traceBefore);
    // Noise-free readings: the update moves the mean towards the truth.
    EXPECT_LT(std::hypot(ekf.mean().x() - truth.x, ekf.mean().y() - truth.y), 0.3 * std::hypot(0.05, 0.05));
    // Paper mode takes the largest innovation first, which is the outlier.
    LidarFusionParams paper;
    paper.mode = LidarFusionMode::Paper;
    paper.maxBeams = 3;
    paper.rLidar = 1.0;
    paper.eta = 0.5;
    LidarFusion paperFusion(paper, caster, pattern);
    Ekf other(Eigen::Vector3d(7.35, 9.55, 0.41), Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
    const LidarFusionReport paperReport = paperFusion.fuse(other, readings);
    EXPECT_EQ(paperReport.fused, 3);
    EXPECT_EQ(paperReport.gated, 0);
}

TEST(LidarFusion, FarGrazingBeamsAreDroppedWhileTheHeadingIsUncertain)
{
    // A robot in a long corridor along x, 0.5 from its side walls: the beams ahead at a small angle hit the walls
    // far away and nearly grazing, where the range bends fastest with the heading.
    fleet::OccupancyGrid g(60, 3);
    for (int x = 0; x < 60; ++x)
    {
        g.setBlocked(x, 0, true);
        g.setBlocked(x, 2, true);
    }
    const RayCaster caster(g, 12.0);
    const BeamPattern pattern(36);
    const fleet::Pose pose{30.5, 1.5, 0.0};
    const std::vector<double> readings = exactReadings(caster, pattern, pose);
    LidarFusionParams params;
    params.minIncidence = 0.05;
    params.cornerMargin = 0.0;
    // The beam at 10 degrees: range 0.5 / sin(10 deg) = 2.88, n.d = 0.17, curvature h (2 - 0.03) / 0.03.
    const RayHit hit = caster.castBeam(pose, pattern, 1);
    const double a = pattern.angle(1);
    const double second = 0.5 * rangeHeadingCurvature(hit, std::cos(a), std::sin(a));
    ASSERT_GT(second, 50.0);
    auto usableAt = [&](double headingVariance)
    {
        LidarFusion fusion(params, caster, pattern);
        Ekf ekf(Eigen::Vector3d(pose.x, pose.y, pose.theta), Eigen::Vector3d(1e-6, 1e-6, headingVariance).asDiagonal());
        return fusion.fuse(ekf, readings).usable;
    };
    // Below the limit for this beam (second * P_tt <= 0.25 sigma_hit) it is usable; far above it, it is not, and
    // neither are the other beams that bend as fast.
    const double limit = params.maxSecondOrder * std::sqrt(params.rLidar) / second;
    EXPECT_GT(usableAt(0.5 * limit), usableAt(4.0 * limit));
    EXPECT_GT(usableAt(4.0 * limit), 0);  // the beams across the corridor stay
}

TEST(LidarFusion, WithTheBeamModelAShortReturnMovesTheBeliefLessThanATrueOne)
{
    // Beside a wall at x = 6, facing it: the beam straight ahead reads the truth, or a return 0.6 short.
    fleet::OccupancyGrid g(8, 8);
    for (int y = 0; y < 8; ++y)
        g.setBlocked(6, y, true);
    const RayCaster caster(g, 12.0);
    const BeamPattern pattern(4);
    const BeamModel model{BeamModelParams{}};
    const fleet::Pose truth{4.5, 4.5, 0.0};
    std::vector<double> readings(4, 12.0);  // only the beam ahead returns
    LidarFusionParams params;
    auto moved = [&](double reading, const BeamModel *m)
    {
        readings[0] = reading;
        LidarFusion fusion(params, caster, pattern, m);
        Ekf ekf(Eigen::Vector3d(truth.x, truth.y, truth.theta), Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
        const LidarFusionReport report = fusion.fuse(ekf, readings);
        EXPECT_EQ(report.fused, 1);
        return std::abs(ekf.mean().x() - truth.x);
    };
    const double h = 1.5;
    // The Kalman update moves the mean by K nu; weighed by the beam model, by beta K nu with beta below one,
    // and far below it for a reading the short returns explain better than the true ones.
    const double kalman = moved(h - 0.6, nullptr);
    const double weighed = moved(h - 0.6, &model);
    EXPECT_NEAR(kalman, 0.01 / (0.01 + params.rLidar) * 0.6, 1e-9);
    const double S = 0.01 + params.rLidar;
    EXPECT_NEAR(weighed, hitProbability(model, h - 0.6, h, -0.6, S) * kalman, 1e-9);
    EXPECT_LT(hitProbability(model, h - 0.6, h, -0.6, S), 0.5);
    EXPECT_GT(hitProbability(model, h, h, 0.0, S), 0.9);
}
