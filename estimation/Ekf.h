#ifndef FLEET_ESTIMATION_EKF_
#define FLEET_ESTIMATION_EKF_

#include <Eigen/Core>

#include "core/Localizer.h"
#include "core/Pose.h"
#include "core/Scenario.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief Extended Kalman filter over the pose (x, y, theta) of paper §III-H. Predict uses the
            unicycle model of eqs. (22)-(24) with F = df/dx and Q = V M V^T (noise on the controls, M =
            diag(sigma_v^2, sigma_omega^2)); every update uses the Joseph form, solves S by LDLT, symmetrises
            P and wraps the heading to [-pi, pi]. A state that would go non-finite throws RuntimeFailure. */
        class Ekf
        {
        public:
            Ekf(const Eigen::Vector3d &mean, const Eigen::Matrix3d &covariance);

            const Eigen::Vector3d &mean() const
            {
                return mean_;
            }
            const Eigen::Matrix3d &covariance() const
            {
                return covariance_;
            }
            Belief belief() const;
            Pose pose() const
            {
                return {mean_.x(), mean_.y(), mean_.z()};
            }

            /** \brief mu- = f(mu, u), P- = F P F^T + V M V^T, both Jacobians at the prior mean. The noise model
                is the simulator's (core/Episode.cpp): a robot commanded (0, 0) stands still exactly, so Q = 0
                for that step. */
            void predict(const Control &u, double dt, const ActuationNoise &noise);

            /** \brief NIS y^T S^-1 y a GPS fix \e z would have, without updating. */
            double positionNis(const Eigen::Vector2d &z, double sigma) const;
            /** \brief P += \e Q (symmetric PSD): widens the belief, e.g. after divergence is detected. */
            void inflate(const Eigen::Matrix3d &Q);

            /** \brief GPS fix z = (x, y) + N(0, sigma^2 I), H = [I2 0]; returns the NIS y^T S^-1 y. */
            double updatePosition(const Eigen::Vector2d &z, double sigma);

            /** \brief Generic update with innovation \e y (m rows), Jacobian \e H (m x 3), noise \e R (m x m)
                and gain K = eta P H^T S^-1 (eta = 1 is the Kalman gain; eta < 1 the paper's damped gain, for
                which only the Joseph form gives the true covariance). Returns the NIS y^T S^-1 y. */
            double update(const Eigen::VectorXd &y, const Eigen::MatrixXd &H, const Eigen::MatrixXd &R,
                          double eta = 1.0);

            /** \brief Scalar update for a reading that is the modelled measurement (innovation \e y, Jacobian \e H,
                noise \e r) with probability \e beta and carries no information about the pose otherwise: the
                probabilistic data association filter with one validated reading (Bar-Shalom & Fortmann, Tracking
                and Data Association, 1988, §6.4). The mean moves by beta K y; the covariance is that of the
                two-component mixture, beta P+ + (1 - beta) P + beta (1 - beta) (K y)(K y)^T, with P+ the Joseph-form
                update. beta = 1 is the Kalman update. Returns the NIS y^2 / S. */
            double updateAssociated(double y, const Eigen::RowVector3d &H, double r, double beta);

        private:
            void requireFinite(const char *stage) const;

            Eigen::Vector3d mean_;
            Eigen::Matrix3d covariance_;
        };

        /** \brief Normalised estimation error e^T P^-1 e with e = truth - mean and the heading error wrapped
            (Bar-Shalom et al. 2001, §5.4). Throws RuntimeFailure when P is not positive definite (for
            example the zero covariance of the truth localizer). */
        double nees(const Belief &belief, const Pose &truth);
    }  // namespace estimation
}  // namespace fleet

#endif
