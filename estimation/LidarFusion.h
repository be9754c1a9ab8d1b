#ifndef FLEET_ESTIMATION_LIDARFUSION_
#define FLEET_ESTIMATION_LIDARFUSION_

#include <Eigen/Core>

#include <vector>

#include "estimation/BeamModel.h"
#include "estimation/Ekf.h"
#include "estimation/RayCaster.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief How range beams are chosen and fused (paper §III-H c). */
        enum class LidarFusionMode
        {
            /** \brief Exactly the paper: the beams with the largest innovation |z_k - h_k| (after dropping
                no-hit and too-close beams), a large R_lidar and the damped gain eta. */
            Paper,
            /** \brief Per-beam chi^2(1) gate on the normalised innovation, then the most informative
                surviving beams (greedy on the covariance reduction), R_lidar = sigma_hit^2, no damping. Beams
                at grazing incidence, near a corner where the hit face can change, whose reading may lie beyond
                z_max, or whose range is too far from linear in the heading under the prior are dropped first.
                With the beam model given, each chosen beam is fused on its own, weighted by the probability that
                its reading is a true return rather than a short or random one (hitProbability,
                Ekf::updateAssociated); without it, all chosen beams are fused in one Kalman update. */
            Gated
        };

        struct LidarFusionParams
        {
            LidarFusionMode mode{LidarFusionMode::Gated};
            int maxBeams{6};            ///< beams fused per update (paper: 3)
            double rLidar{0.04};        ///< per-beam range variance R_lidar (cells^2)
            double eta{1.0};            ///< gain damping (paper mode only)
            double gate{10.828};        ///< chi^2(1) gate on nu^2 / S (gated mode; 10.828 = 99.9 %)
            double minRange{0.3};       ///< readings or predictions closer than this are dropped
            double cornerMargin{0.05};  ///< gated: drop hits this close (plus 3 sigma) to a face-changing corner
            double minIncidence{0.2};   ///< gated: drop beams with |n.d| below this (grazing incidence)
            /** \brief gated: drop beams whose second-order range term in the heading under the prior,
                0.5 rangeHeadingCurvature P_thetatheta, exceeds this many sqrt(R_lidar). */
            double maxSecondOrder{0.25};
        };

        /** \brief Probability that reading \e z of a beam with expected range \e h and innovation \e nu (variance
            \e S, prior and sensor noise) is a true return, by Bayes' rule on the beam model's components: w_hit
            N(nu; 0, S) against w_short p_short(z | h) + w_rand p_rand(z). The max-range component does not enter:
            readings at z_max are never fused. */
        double hitProbability(const BeamModel &model, double z, double h, double nu, double S);

        /** \brief What one LiDAR update did. */
        struct LidarFusionReport
        {
            int usable{0};    ///< beams left after the geometric checks
            int gated{0};     ///< usable beams rejected by the chi^2 gate
            int fused{0};     ///< beams in the update
            double nis{0.0};  ///< NIS of the fused batch (0 when nothing was fused)
        };

        /** \brief Fuses one LiDAR scan into an EKF: casts every beam from the mean, compares with the readings,
            selects beams by the mode's rule and updates with the analytic range Jacobians.
            Keeps its buffers between calls, so a scan allocates only when the beam count grows. */
        class LidarFusion
        {
        public:
            /** \brief \e model (may be null) lets the gated mode weigh each reading by how likely it is a true
                return. */
            LidarFusion(const LidarFusionParams &params, const RayCaster &caster, const BeamPattern &pattern,
                        const BeamModel *model = nullptr);

            const LidarFusionParams &params() const
            {
                return params_;
            }

            /** \brief \e readings holds one range per beam of the pattern (z_max = no return). */
            LidarFusionReport fuse(Ekf &ekf, const std::vector<double> &readings);

            /** \brief True when a hit at (\e px, \e py) lies within \e margin of an end of its face where the
                surface turns (the neighbour along the face is free, or the cell in front of it is blocked): there
                the hit face, and with it the Jacobian, can change under a small pose error. */
            static bool nearFaceCorner(const RayCaster &caster, const RayHit &hit, double px, double py, double margin);

        private:
            struct Candidate
            {
                int beam{0};
                double innovation{0.0};
                Eigen::RowVector3d H{Eigen::RowVector3d::Zero()};
            };

            bool usable(const RayHit &hit, double reading, double nd) const;
            void selectPaper();
            void selectGated(const Eigen::Matrix3d &P);
            double fuseAssociated(Ekf &ekf, const std::vector<double> &readings) const;

            LidarFusionParams params_;
            const RayCaster *caster_;
            const BeamPattern *pattern_;
            const BeamModel *model_;
            std::vector<RayHit> predicted_;
            std::vector<Candidate> candidates_;
            std::vector<Candidate> selected_;
            int gatedOut_{0};
        };
    }  // namespace estimation
}  // namespace fleet

#endif
