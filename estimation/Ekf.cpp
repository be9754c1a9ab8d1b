#include "estimation/Ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <cmath>
#include <string>

#include "core/Error.h"

namespace fleet
{
    namespace estimation
    {
        Ekf::Ekf(const Eigen::Vector3d &mean, const Eigen::Matrix3d &covariance) : mean_(mean), covariance_(covariance)
        {
            mean_.z() = wrapAngle(mean_.z());
            requireFinite("initialisation");
        }

        Belief Ekf::belief() const
        {
            Belief b;
            b.mean = mean_;
            b.covariance = covariance_;
            return b;
        }

        void Ekf::requireFinite(const char *stage) const
        {
            if (!mean_.allFinite() || !covariance_.allFinite())
                throw RuntimeFailure(std::string("EKF state became non-finite after ") + stage);
        }

        void Ekf::predict(const Control &u, double dt, const ActuationNoise &noise)
        {
            const double c = std::cos(mean_.z());
            const double s = std::sin(mean_.z());
            Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
            F(0, 2) = -u.v * s * dt;
            F(1, 2) = u.v * c * dt;
            Eigen::Matrix<double, 3, 2> V;
            V << dt * c, 0.0, dt * s, 0.0, 0.0, dt;
            const bool moving = u.v != 0.0 || u.omega != 0.0;
            const Eigen::Vector2d M =
                moving ? Eigen::Vector2d(noise.sigmaV * noise.sigmaV, noise.sigmaOmega * noise.sigmaOmega)
                       : Eigen::Vector2d::Zero();
            mean_.x() += u.v * c * dt;
            mean_.y() += u.v * s * dt;
            mean_.z() = wrapAngle(mean_.z() + u.omega * dt);
            covariance_ = F * covariance_ * F.transpose() + V * M.asDiagonal() * V.transpose();
            covariance_ = 0.5 * (covariance_ + covariance_.transpose());
            requireFinite("predict");
        }

        double Ekf::positionNis(const Eigen::Vector2d &z, double sigma) const
        {
            const Eigen::Vector2d y = z - mean_.head<2>();
            const Eigen::Matrix2d S = covariance_.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * sigma * sigma;
            return y.dot(S.ldlt().solve(y));
        }

        void Ekf::inflate(const Eigen::Matrix3d &Q)
        {
            covariance_ += 0.5 * (Q + Q.transpose());
            requireFinite("inflate");
        }

        double Ekf::updatePosition(const Eigen::Vector2d &z, double sigma)
        {
            Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, 3);
            H(0, 0) = 1.0;
            H(1, 1) = 1.0;
            const Eigen::VectorXd y = z - mean_.head<2>();
            const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2) * (sigma * sigma);
            return update(y, H, R, 1.0);
        }

        double Ekf::update(const Eigen::VectorXd &y, const Eigen::MatrixXd &H, const Eigen::MatrixXd &R, double eta)
        {
            const Eigen::MatrixXd PHt = covariance_ * H.transpose();
            Eigen::MatrixXd S = H * PHt + R;
            S = 0.5 * (S + S.transpose());
            const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
            if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !S.allFinite())
                throw RuntimeFailure("EKF update: innovation covariance S is not positive definite");
            // K = eta P H^T S^-1, from S^-1 (H P) since S and P are symmetric.
            const Eigen::MatrixXd K = eta * ldlt.solve(PHt.transpose()).transpose();
            const double nis = y.dot(ldlt.solve(y));
            mean_ += K * y;
            mean_.z() = wrapAngle(mean_.z());
            const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - K * H;
            covariance_ = A * covariance_ * A.transpose() + K * R * K.transpose();
            covariance_ = 0.5 * (covariance_ + covariance_.transpose());
            requireFinite("update");
            return nis;
        }

        double Ekf::updateAssociated(double y, const Eigen::RowVector3d &H, double r, double beta)
        {
            const Eigen::Vector3d PHt = covariance_ * H.transpose();
            const double S = H.dot(PHt) + r;
            if (!(S > 0.0) || !std::isfinite(S))
                throw RuntimeFailure("EKF update: innovation covariance S is not positive definite");
            const Eigen::Vector3d K = PHt / S;
            const Eigen::Vector3d shift = K * y;
            const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - K * H;
            const Eigen::Matrix3d updated = A * covariance_ * A.transpose() + r * K * K.transpose();
            covariance_ = beta * updated + (1.0 - beta) * covariance_ + beta * (1.0 - beta) * shift * shift.transpose();
            covariance_ = 0.5 * (covariance_ + covariance_.transpose());
            mean_ += beta * shift;
            mean_.z() = wrapAngle(mean_.z());
            requireFinite("update");
            return y * y / S;
        }

        double nees(const Belief &belief, const Pose &truth)
        {
            const Eigen::Vector3d e(truth.x - belief.mean.x(), truth.y - belief.mean.y(),
                                    wrapAngle(truth.theta - belief.mean.z()));
            const Eigen::LDLT<Eigen::Matrix3d> ldlt(belief.covariance);
            if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.vectorD().minCoeff() <= 0.0)
                throw RuntimeFailure("nees: covariance is not positive definite");
            return e.dot(ldlt.solve(e));
        }
    }  // namespace estimation
}  // namespace fleet
