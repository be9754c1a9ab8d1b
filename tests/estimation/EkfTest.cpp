// The EKF against closed forms: a linear case (random walk and static position observed by GPS), the damped
// Joseph update in one dimension, the predicted covariance against a numeric linearisation of the motion
// model, heading wrap through +-pi, non-finite states reported as RuntimeFailure, and the associated update
// against the posterior of a reading that may be clutter, integrated numerically.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>

#include "core/Error.h"
#include "core/Random.h"
#include "estimation/BeamModel.h"
#include "estimation/Ekf.h"
#include "estimation/LidarFusion.h"

namespace
{
    using fleet::estimation::Ekf;

    Eigen::Vector3d motion(const Eigen::Vector3d &s, double v, double w, double dt)
    {
        return {s.x() + v * std::cos(s.z()) * dt, s.y() + v * std::sin(s.z()) * dt, s.z() + w * dt};
    }
}  // namespace

TEST(Ekf, StandingStillWithGpsMatchesTheClosedForm)
{
    // v = 0 and omega = 0: no motion and no process noise, so n GPS fixes give the information-form mean and
    // variance exactly: P = 1 / (1/P0 + n/r), mu = P (mu0/P0 + sum z / r).
    const double p0 = 0.7, r = 0.09, dt = 0.1;
    Ekf ekf(Eigen::Vector3d(3.0, 4.0, 0.2), Eigen::Vector3d(p0, p0, 0.05).asDiagonal());
    std::mt19937_64 rng(1);
    double sumX = 0.0, sumY = 0.0;
    const int n = 40;
    for (int i = 0; i < n; ++i)
    {
        ekf.predict({0.0, 0.0}, dt, {0.05, 0.05});
        const Eigen::Vector2d z(3.3 + fleet::gaussian(rng, 0.3), 3.8 + fleet::gaussian(rng, 0.3));
        sumX += z.x();
        sumY += z.y();
        ekf.updatePosition(z, std::sqrt(r));
    }
    const double P = 1.0 / (1.0 / p0 + n / r);
    EXPECT_NEAR(ekf.covariance()(0, 0), P, 1e-13);
    EXPECT_NEAR(ekf.covariance()(1, 1), P, 1e-13);
    EXPECT_NEAR(ekf.mean().x(), P * (3.0 / p0 + sumX / r), 1e-12);
    EXPECT_NEAR(ekf.mean().y(), P * (4.0 / p0 + sumY / r), 1e-12);
    EXPECT_NEAR(ekf.covariance()(2, 2), 0.05, 1e-15);  // unobserved and not moving: unchanged
    EXPECT_NEAR(ekf.covariance()(0, 1), 0.0, 1e-15);
}

TEST(Ekf, RandomWalkReachesTheRiccatiSteadyState)
{
    // Heading fixed at 0 (no heading noise, no turning) and v != 0: x is a random walk with q = sigma_v^2 dt^2
    // observed by GPS every step, whose variance converges to the scalar Riccati fixed point; y has no process
    // noise, so its variance is the information-form 1 / (1/P0 + n/r).
    const double dt = 0.1, sv = 0.2, r = 0.25;
    Ekf ekf(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 1e-30).asDiagonal());
    for (int i = 0; i < 3000; ++i)
    {
        ekf.predict({1.0, 0.0}, dt, {sv, 0.0});
        ekf.updatePosition(Eigen::Vector2d(ekf.mean().x(), 0.0), std::sqrt(r));
    }
    const double q = sv * sv * dt * dt;
    const double prior = 0.5 * (q + std::sqrt(q * q + 4.0 * q * r));  // steady state of P- = P+ + q
    const double posterior = prior * r / (prior + r);
    EXPECT_NEAR(ekf.covariance()(0, 0), posterior, 1e-12);
    // y: no process noise, 3000 fixes.
    EXPECT_NEAR(ekf.covariance()(1, 1), 1.0 / (1.0 + 3000 / r), 1e-12);
}

TEST(Ekf, DampedGainUsesTheJosephCovariance)
{
    // One scalar measurement of x with gain eta k: P+ = (1 - eta k)^2 P + (eta k)^2 r, mean + eta k y.
    const double P = 0.5, r = 0.2, eta = 0.4, y = 0.3;
    Ekf ekf(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(P, 0.3, 0.1).asDiagonal());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, 3);
    H(0, 0) = 1.0;
    const double nis = ekf.update(Eigen::VectorXd::Constant(1, y), H, Eigen::MatrixXd::Constant(1, 1, r), eta);
    const double k = P / (P + r);
    EXPECT_NEAR(ekf.covariance()(0, 0), (1 - eta * k) * (1 - eta * k) * P + eta * eta * k * k * r, 1e-15);
    EXPECT_NEAR(ekf.mean().x(), 1.0 + eta * k * y, 1e-15);
    EXPECT_NEAR(nis, y * y / (P + r), 1e-15);
    EXPECT_NEAR(ekf.covariance()(1, 1), 0.3, 1e-15);
    // The short form (1 - eta k) P would overstate the variance by eta (1 - eta) k P.
    EXPECT_GT((1 - eta * k) * P - ekf.covariance()(0, 0), 0.0);
}

TEST(Ekf, AssociatedUpdateIsKalmanAtCertaintyAndNothingAtZero)
{
    Eigen::Matrix3d P0;
    P0 << 0.04, 0.01, -0.005, 0.01, 0.09, 0.002, -0.005, 0.002, 0.01;
    const Eigen::Vector3d mu(2.0, -1.0, 0.3);
    const Eigen::RowVector3d H(0.6, -1.2, 2.5);
    const double y = 0.17, r = 0.04;
    Ekf kalman(mu, P0), certain(mu, P0), none(mu, P0);
    Eigen::MatrixXd Hm(1, 3);
    Hm.row(0) = H;
    const double nis = kalman.update(Eigen::VectorXd::Constant(1, y), Hm, Eigen::MatrixXd::Constant(1, 1, r));
    EXPECT_NEAR(certain.updateAssociated(y, H, r, 1.0), nis, 1e-12);
    EXPECT_LT((certain.mean() - kalman.mean()).norm(), 1e-12);
    EXPECT_LT((certain.covariance() - kalman.covariance()).cwiseAbs().maxCoeff(), 1e-12);
    none.updateAssociated(y, H, r, 0.0);
    EXPECT_LT((none.mean() - mu).norm(), 1e-15);
    EXPECT_LT((none.covariance() - P0).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Ekf, AssociatedUpdateMatchesTheExactPosteriorOfABeamThatMayBeAnOutlier)
{
    // One coordinate, a range reading z = x + N(0, r) with probability w_hit and a short or random return
    // otherwise (densities of the beam model at the expected range h, not depending on x near the prior). The
    // posterior p(x | z) ~ N(x; m, P) (w_hit N(z; x, r) + c) integrated on a fine grid gives the mean and variance
    // that the update with beta = hitProbability must reproduce.
    using namespace fleet::estimation;
    const BeamModel model{BeamModelParams{}};
    const double r = model.params().sigmaHit * model.params().sigmaHit;
    for (const double h : {0.5, 1.0, 4.0})
        for (const double P : {0.0004, 0.004, 0.04})
            for (const double nu : {0.0, -0.2, -0.5, 0.3, -0.9})
            {
                const double z = h + nu;
                if (z <= 0.0)
                    continue;
                const double c =
                    model.weightShort() * model.shortDensity(z, h) + model.weightRand() * model.randDensity(z);
                // x is the true range; prior N(h, P).
                double m0 = 0, m1 = 0, m2 = 0;
                const int n = 200000;
                const double half = 12.0 * std::sqrt(P), dx = 2 * half / n;
                for (int i = 0; i < n; ++i)
                {
                    const double x = h - half + (i + 0.5) * dx;
                    const double prior = std::exp(-0.5 * (x - h) * (x - h) / P);
                    const double like =
                        model.weightHit() * std::exp(-0.5 * (z - x) * (z - x) / r) / std::sqrt(2 * M_PI * r) + c;
                    m0 += prior * like * dx;
                    m1 += prior * like * x * dx;
                    m2 += prior * like * x * x * dx;
                }
                const double mean = m1 / m0, var = m2 / m0 - mean * mean;
                Ekf ekf(Eigen::Vector3d(h, 0.0, 0.0), Eigen::Vector3d(P, 1.0, 1.0).asDiagonal());
                const double beta = hitProbability(model, z, h, nu, P + r);
                ekf.updateAssociated(nu, Eigen::RowVector3d(1.0, 0.0, 0.0), r, beta);
                EXPECT_NEAR(ekf.mean().x(), mean, 1e-6 * std::sqrt(P)) << "h " << h << " P " << P << " nu " << nu;
                EXPECT_NEAR(ekf.covariance()(0, 0), var, 1e-5 * P) << "h " << h << " P " << P << " nu " << nu;
                EXPECT_NEAR(ekf.covariance()(1, 1), 1.0, 1e-15);
            }
}

TEST(Ekf, PredictedCovarianceMatchesANumericLinearisation)
{
    const Eigen::Vector3d mu(2.0, -1.0, 2.3);
    Eigen::Matrix3d P0;
    P0 << 0.04, 0.01, -0.005, 0.01, 0.09, 0.002, -0.005, 0.002, 0.01;
    const double v = 0.8, w = -0.6, dt = 0.1, sv = 0.05, sw = 0.07;
    Ekf ekf(mu, P0);
    ekf.predict({v, w}, dt, {sv, sw});
    // F = df/dx and V = df/du by central differences of the motion model.
    const double h = 1e-6;
    Eigen::Matrix3d F;
    for (int j = 0; j < 3; ++j)
    {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(j) * h;
        F.col(j) = (motion(mu + e, v, w, dt) - motion(mu - e, v, w, dt)) / (2 * h);
    }
    Eigen::Matrix<double, 3, 2> V;
    V.col(0) = (motion(mu, v + h, w, dt) - motion(mu, v - h, w, dt)) / (2 * h);
    V.col(1) = (motion(mu, v, w + h, dt) - motion(mu, v, w - h, dt)) / (2 * h);
    const Eigen::Matrix3d expected =
        F * P0 * F.transpose() + V * Eigen::Vector2d(sv * sv, sw * sw).asDiagonal() * V.transpose();
    EXPECT_LT((ekf.covariance() - expected).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((ekf.mean() - motion(mu, v, w, dt)).norm(), 1e-15);
}

TEST(Ekf, HeadingWrapsThroughPi)
{
    Ekf ekf(Eigen::Vector3d(5.0, 5.0, M_PI - 0.01), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    ekf.predict({0.0, 0.5}, 0.1, {0.0, 0.0});  // +0.05 rad
    EXPECT_NEAR(ekf.mean().z(), -M_PI + 0.04, 1e-12);
    // A robot circling many times, tracked by GPS: the wrapped heading error must stay small through every
    // crossing of +-pi (an unwrapped difference would jump by 2 pi).
    std::mt19937_64 rng(3);
    Eigen::Vector3d truth(5.0, 5.0, 3.0);
    Ekf f(truth, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
    const fleet::ActuationNoise noise{0.05, 0.05};
    int crossings = 0;
    double previous = truth.z();
    for (int step = 0; step < 2000; ++step)
    {
        const double v = 1.0, w = 0.8, dt = 0.1;
        truth = motion(truth, v + fleet::gaussian(rng, noise.sigmaV), w + fleet::gaussian(rng, noise.sigmaOmega), dt);
        truth.z() = fleet::wrapAngle(truth.z());
        f.predict({v, w}, dt, noise);
        if (step % 5 == 0)
            f.updatePosition(truth.head<2>() + Eigen::Vector2d(fleet::gaussian(rng, 0.2), fleet::gaussian(rng, 0.2)),
                             0.2);
        ASSERT_LE(std::abs(f.mean().z()), M_PI);
        ASSERT_LT(std::abs(fleet::wrapAngle(truth.z() - f.mean().z())), 0.5) << "step " << step;
        if (std::abs(f.mean().z() - previous) > M_PI)
            ++crossings;
        previous = f.mean().z();
        fleet::Belief b = f.belief();
        ASSERT_LT(fleet::estimation::nees(b, {truth.x(), truth.y(), truth.z()}), 40.0);
    }
    EXPECT_GT(crossings, 20);
}

TEST(Ekf, NeesWrapsTheHeadingErrorAndNeedsAPositiveDefiniteCovariance)
{
    fleet::Belief b;
    b.mean = Eigen::Vector3d(1.0, 1.0, M_PI - 0.01);
    b.covariance = Eigen::Vector3d(0.1, 0.1, 0.01).asDiagonal();
    EXPECT_NEAR(fleet::estimation::nees(b, {1.0, 1.0, -M_PI + 0.01}), 0.02 * 0.02 / 0.01, 1e-12);
    EXPECT_NEAR(fleet::estimation::nees(b, {1.3, 0.9, M_PI - 0.01}), (0.09 + 0.01) / 0.1, 1e-12);
    b.covariance.setZero();
    EXPECT_THROW(fleet::estimation::nees(b, {1.0, 1.0, 0.0}), fleet::RuntimeFailure);
}

TEST(Ekf, NonFiniteStateIsReportedNotPropagated)
{
    Ekf ekf(Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Matrix3d::Identity() * 0.01);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ekf.predict({nan, 0.0}, 0.1, {0.01, 0.01}), fleet::RuntimeFailure);
    Ekf other(Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Matrix3d::Identity() * 0.01);
    EXPECT_THROW(other.updatePosition(Eigen::Vector2d(nan, 1.0), 0.5), fleet::RuntimeFailure);
    EXPECT_THROW(Ekf(Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Matrix3d::Identity()), fleet::RuntimeFailure);
}
