#ifndef FLEET_ESTIMATION_EKFLOCALIZER_
#define FLEET_ESTIMATION_EKFLOCALIZER_

#include <memory>
#include <optional>
#include <vector>

#include "core/Localizer.h"
#include "core/World.h"
#include "estimation/BeamModel.h"
#include "estimation/Ekf.h"
#include "estimation/EstimationConfig.h"
#include "estimation/LidarFusion.h"
#include "estimation/RayCaster.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief Running counts of what a localizer's filter did, for reports and tests. */
        struct LocalizerStats
        {
            int gpsUpdates{0};
            int lidarUpdates{0};  ///< LiDAR scans that fused at least one beam
            int lidarScans{0};
            long beamsFused{0};
            long beamsGated{0};
            double gpsNisSum{0.0};    ///< sum of the GPS NIS values (chi^2(2) each when consistent)
            double lidarNisSum{0.0};  ///< sum of the LiDAR batch NIS values
            long lidarNisDof{0};      ///< degrees of freedom behind lidarNisSum (beams fused)
            int recoveries{0};        ///< times the covariance was widened after divergence was detected
        };

        /** \brief The sensors and map a localizer shares with the others of its episode: the ray caster on the
            planning grid, the beam pattern and the beam model. Built once per episode. */
        struct SensorSuite
        {
            std::shared_ptr<const RayCaster> caster;
            std::shared_ptr<const BeamPattern> pattern;
            std::shared_ptr<const BeamModel> beamModel;
        };

        /** \brief SensorSuite for \e config on \e planningGrid (validates the config). */
        SensorSuite makeSensorSuite(const EstimationConfig &config, const OccupancyGrid &planningGrid);

        /** \brief A robot's EKF localizer (paper §III-H). Each step: predict with the commanded control and
            the actuation-noise model; at GPS steps draw a fix from the true pose and fuse it; at LiDAR steps
            (paper or gated mode) cast the K beams from the true pose, draw each reading from the beam model
            and fuse the scan. All draws come from the rng passed to step(), in that order. */
        class EkfLocalizer : public Localizer
        {
        public:
            EkfLocalizer(const Pose &start, const EstimationConfig &config, SensorSuite sensors,
                         const ActuationNoise &noise);

            void step(int stepIndex, const Pose &truePose, const Control &commanded, double dt,
                      std::mt19937_64 &rng) override;
            Belief belief() const override
            {
                return ekf_.belief();
            }
            std::vector<Vec2> lastScanEndpoints() const override
            {
                return endpoints_;
            }

            const LocalizerStats &stats() const
            {
                return stats_;
            }
            const Ekf &filter() const
            {
                return ekf_;
            }
            /** \brief The readings of the last scan, one per beam (z_max = no return). */
            const std::vector<double> &lastReadings() const
            {
                return readings_;
            }

        private:
            void senseGps(const Pose &truePose, std::mt19937_64 &rng);
            void senseLidar(const Pose &truePose, std::mt19937_64 &rng);
            bool recovers() const
            {
                return config_.recovery && config_.mode != EstimationMode::Paper;
            }
            void widen();

            EstimationConfig config_;
            SensorSuite sensors_;
            ActuationNoise noise_;
            Ekf ekf_;
            std::optional<LidarFusion> fusion_;
            int lidarInterval_{1};
            std::vector<RayHit> truth_;
            std::vector<double> readings_;
            std::vector<Vec2> endpoints_;
            LocalizerStats stats_;
            int suspectScans_{0};
            int suspectFixes_{0};
        };

        /** \brief The factory the episode loop calls per robot: TruthLocalizer for mode off, else an
            EkfLocalizer whose mean starts at the robot's start pose with covariance P0. The ray caster is built
            once here and shared. \e noise must be the simulator's actuation noise. */
        LocalizerFactory makeLocalizerFactory(const EstimationConfig &config, const OccupancyGrid &planningGrid,
                                              const ActuationNoise &noise);

        /** \brief The factory for \e world as its scenario describes it (what `fleet run` uses): the scenario's
            `estimation:` section (the default configuration when it has none), with \e mode replacing the section's
            mode when given, on the world's planning grid and actuation noise. */
        LocalizerFactory scenarioLocalizerFactory(const World &world, std::optional<EstimationMode> mode = {});
    }  // namespace estimation
}  // namespace fleet

#endif
