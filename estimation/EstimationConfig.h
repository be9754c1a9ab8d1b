#ifndef FLEET_ESTIMATION_ESTIMATIONCONFIG_
#define FLEET_ESTIMATION_ESTIMATIONCONFIG_

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

#include "estimation/BeamModel.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief What each robot localizes with (paper §III-H). */
        enum class EstimationMode
        {
            Off,            ///< no filter: the controller sees the true pose
            DeadReckoning,  ///< EKF prediction only (odometry), no measurement
            Gps,            ///< EKF with GPS fixes only
            Paper,          ///< GPS plus LiDAR fused as in paper §III-H
            Gated           ///< GPS plus chi^2-gated LiDAR fusion (the default)
        };

        /** \brief "off", "dead-reckoning", "gps", "paper", "gated". */
        std::string modeName(EstimationMode mode);
        /** \brief Inverse of modeName(); InputError naming \e where for anything else. */
        EstimationMode parseMode(const std::string &name, const std::string &where);

        /** \brief Settings of the sensors and the filter, the `estimation:` section of a scenario. Lengths in
            cells, variances in cells^2 (rad^2 for the heading), intervals in simulation steps. The actuation
            noise is not here: it belongs to the scenario's motion model and is passed to the factory, so
            the filter's Q always equals the simulator's noise. */
        struct EstimationConfig
        {
            EstimationMode mode{EstimationMode::Gated};

            int gpsInterval{10};   ///< a GPS fix at every step with stepIndex % gpsInterval == 0
            double gpsSigma{0.5};  ///< std dev of each GPS coordinate (cells)

            int beams{36};         ///< K beams over 360 degrees
            BeamModelParams beam;  ///< z_max, sigma_hit, lambda_short, mixture weights
            double minRange{0.3};  ///< readings or predictions closer than this are dropped ("too close")

            int paperInterval{4};     ///< LiDAR update every 4th step (paper)
            int paperBeams{3};        ///< the 3 largest innovations (paper)
            double paperRLidar{1.0};  ///< large R_lidar (cells^2), 25 sigma_hit^2
            double paperEta{0.5};     ///< damped gain factor eta in (0, 1]

            int gatedInterval{2};         ///< LiDAR update every 2nd step
            int gatedBeams{4};            ///< at most this many surviving beams per update
            double gatedRLidar{0.04};     ///< R_lidar (cells^2); sigma_hit^2 unless set
            double gatedGate{10.828};     ///< chi^2(1) gate on nu^2/S (10.828 = 99.9 %)
            double cornerMargin{0.05};    ///< extra distance to a face-changing corner (cells)
            double minIncidence{0.2};     ///< smallest |cos| between beam and face normal
            double maxSecondOrder{0.25};  ///< largest second-order heading term of a fused range, in sqrt(R_lidar)

            /** \brief Divergence recovery (gps and gated modes; never in paper mode, which stays as written).
                When the belief has left the truth behind with a small covariance, the chi^2 gate rejects the
                very readings that would correct it. The filter widens P by (sigma_gps^2, sigma_gps^2,
                recoveryHeadingVariance) when recoveryGpsFixes consecutive GPS fixes have an NIS above
                recoveryGpsNis (chi^2(2) 99.9 %; a single such fix is the tail of a consistent filter's NIS, one
                in a thousand), or when at least half of the usable beams are gated out in recoveryScans
                consecutive scans. */
            bool recovery{true};
            double recoveryGpsNis{13.816};
            int recoveryGpsFixes{2};
            int recoveryScans{3};
            double recoveryHeadingVariance{0.01};

            /** \brief Initial covariance P0 around the known start pose (eq. 11). */
            Eigen::Matrix3d initialCovariance{Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal()};

            bool usesFilter() const
            {
                return mode != EstimationMode::Off;
            }
            bool usesGps() const
            {
                return mode == EstimationMode::Gps || mode == EstimationMode::Paper || mode == EstimationMode::Gated;
            }
            bool usesLidar() const
            {
                return mode == EstimationMode::Paper || mode == EstimationMode::Gated;
            }
        };

        /** \brief Accepted ranges: counts and intervals in [1, kMaxCount]; every other number (ranges, sigmas,
            R values, gates, variances) in [0, kMaxMagnitude], or (0, kMaxMagnitude] where zero makes no sense; the
            entries of the initial covariance within +-kMaxInitialVariance (cells^2, rad^2), so the filter's
            arithmetic stays well inside double precision. */
        constexpr int kMaxCount = 1000000;
        constexpr double kMaxMagnitude = 1e6;
        constexpr double kMaxInitialVariance = 1e4;

        /** \brief Checks every field; InputError at \e where + "." + the field (values outside the ranges
            above, eta outside (0, 1], a P0 that is not symmetric positive definite). */
        void validate(const EstimationConfig &config, const std::string &where);
        /** \brief The same checks, each error located by \e where("gps.sigma"). */
        void validate(const EstimationConfig &config, const std::function<std::string(const std::string &)> &where);

        /** \brief Reads a scenario's `estimation:` mapping (keys in docs/estimation.md; omitted keys keep the
            defaults above; unknown keys are errors) and validates it. Errors are InputErrors located as
            `file:line: estimation.gps.sigma: problem` (YamlFields), with \e file the scenario and \e path the
            section's path. */
        EstimationConfig fromYaml(const YAML::Node &node, const std::string &file,
                                  const std::string &path = "estimation");
    }  // namespace estimation
}  // namespace fleet

#endif
