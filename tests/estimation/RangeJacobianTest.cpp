// The analytic range Jacobian from the hit face against central differences of the exact cast range, on
// random poses over real maps; and the gated fusion's geometric checks.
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
}  // namespace

TEST(RangeJacobian, AnalyticMatchesNumericOnRandomPoses)
{
    int compared = 0;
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
    std::vector<double> readings(36);
    for (int k = 0; k < 36; ++k)
        readings[static_cast<std::size_t>(k)] = caster.castBeam(truth, pattern, k).range;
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

TEST(LidarFusion, GateMomentsMatchNumericIntegrationOfTheBeamModel)
{
    // Oracle: the moments of nu = z - h over the gate window by a fine midpoint rule on the model's own
    // densities (true returns as N(0, S) on the readings' range [-h, z_max - h], renormalised there as the
    // sensor's truncated draw is; short and random returns from BeamModel::shortDensity/randDensity).
    const BeamModel model{BeamModelParams{}};
    for (const double h : {0.4, 1.0, 3.0, 7.5, 11.8})
        for (const double S : {0.04, 0.1, 0.5})
        {
            const double gate = 10.828, half = std::sqrt(gate * S);
            // Piecewise, so no midpoint straddles a jump of the densities (at z = 0, z = h and z = z_max).
            std::vector<double> cuts{-half, half};
            for (const double c : {-h, 0.0, model.params().maxRange - h})
                if (c > -half && c < half)
                    cuts.push_back(c);
            std::sort(cuts.begin(), cuts.end());
            const double zMax = model.params().maxRange;
            const double hitNorm = 0.5 * (std::erf((zMax - h) / std::sqrt(2 * S)) + std::erf(h / std::sqrt(2 * S)));
            double m0 = 0, m1 = 0, m2 = 0;
            for (std::size_t s = 0; s + 1 < cuts.size(); ++s)
            {
                const int n = 100000;
                const double dz = (cuts[s + 1] - cuts[s]) / n;
                for (int i = 0; i < n; ++i)
                {
                    const double nu = cuts[s] + (i + 0.5) * dz;
                    const bool readable = nu >= -h && nu <= zMax - h;
                    const double hit =
                        readable ? std::exp(-0.5 * nu * nu / S) / std::sqrt(2 * M_PI * S) / hitNorm : 0.0;
                    const double p = model.weightHit() * hit + model.weightShort() * model.shortDensity(h + nu, h) +
                                     model.weightRand() * model.randDensity(h + nu);
                    m0 += p * dz;
                    m1 += p * nu * dz;
                    m2 += p * nu * nu * dz;
                }
            }
            const GateMoments gm = gatedInnovationMoments(model, h, S, gate);
            EXPECT_NEAR(gm.bias, m1 / m0, 1e-6 * std::sqrt(S)) << "h " << h << " S " << S;
            EXPECT_NEAR(gm.variance, m2 / m0 - (m1 / m0) * (m1 / m0), 1e-5 * S) << "h " << h << " S " << S;
            if (h > half)
            {
                EXPECT_LT(gm.bias, 0.0);  // short returns, and true returns cut off at z_max, lie below h
            }
        }
}
