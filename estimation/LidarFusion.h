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
                at grazing incidence or near a corner where the hit face can change are dropped first; with the
                beam model given, the short and random returns that still fall inside the gate, and the true
                returns cut off at z_max (which read short near the end of the range), are accounted for by
                matching the mean and variance of what the gate lets through (gatedInnovationMoments). */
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
        };

        /** \brief Mean and variance of the innovation z - h of the readings a chi^2 gate lets through, under
            the beam model: the true returns (N(0, S) cut to the readings' range [0, z_max] and renormalised, as
            the sensor draws them, then truncated to the gate) plus the short and random returns
            that happen to fall inside the gate window |z - h| <= sqrt(gate S) (the short ones only below h, so
            they bias the innovation). */
        struct GateMoments
        {
            double bias{0.0};
            double variance{0.0};
        };
        GateMoments gatedInnovationMoments(const BeamModel &model, double h, double S, double gate);

        /** \brief What one LiDAR update did. */
        struct LidarFusionReport
        {
            int usable{0};    ///< beams left after the geometric checks
            int gated{0};     ///< usable beams rejected by the chi^2 gate
            int fused{0};     ///< beams in the update
            double nis{0.0};  ///< NIS of the fused batch (0 when nothing was fused)
        };

        /** \brief Fuses one LiDAR scan into an EKF: casts every beam from the mean, compares with the readings,
            selects beams by the mode's rule and makes one batch update with the analytic range Jacobians.
            Keeps its buffers between calls, so a scan allocates only when the beam count grows. */
        class LidarFusion
        {
        public:
            /** \brief \e model (may be null) lets the gated mode account for the outliers inside its gate. */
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
                double r{0.0};  ///< this beam's noise variance in the update
            };

            bool usable(const RayHit &hit, double reading, double nd) const;
            void selectPaper();
            void selectGated(const Eigen::Matrix3d &P);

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
