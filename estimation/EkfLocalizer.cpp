#include "estimation/EkfLocalizer.h"

#include <cmath>

#include "core/Random.h"

namespace fleet
{
    namespace estimation
    {
        SensorSuite makeSensorSuite(const EstimationConfig &config, const OccupancyGrid &planningGrid)
        {
            validate(config, "estimation");
            SensorSuite s;
            s.caster = std::make_shared<RayCaster>(planningGrid, config.beam.maxRange);
            s.pattern = std::make_shared<BeamPattern>(config.beams);
            s.beamModel = std::make_shared<BeamModel>(config.beam);
            return s;
        }

        namespace
        {
            LidarFusionParams fusionParams(const EstimationConfig &c)
            {
                LidarFusionParams p;
                p.minRange = c.minRange;
                if (c.mode == EstimationMode::Paper)
                {
                    p.mode = LidarFusionMode::Paper;
                    p.maxBeams = c.paperBeams;
                    p.rLidar = c.paperRLidar;
                    p.eta = c.paperEta;
                }
                else
                {
                    p.mode = LidarFusionMode::Gated;
                    p.maxBeams = c.gatedBeams;
                    p.rLidar = c.gatedRLidar;
                    p.eta = 1.0;
                    p.gate = c.gatedGate;
                    p.cornerMargin = c.cornerMargin;
                    p.minIncidence = c.minIncidence;
                    p.maxSecondOrder = c.maxSecondOrder;
                }
                return p;
            }
        }  // namespace

        EkfLocalizer::EkfLocalizer(const Pose &start, const EstimationConfig &config, SensorSuite sensors,
                                   const ActuationNoise &noise)
            : config_(config)
            , sensors_(std::move(sensors))
            , noise_(noise)
            , ekf_(Eigen::Vector3d(start.x, start.y, start.theta), config.initialCovariance)
        {
            if (config_.usesLidar())
            {
                fusion_.emplace(fusionParams(config_), *sensors_.caster, *sensors_.pattern, sensors_.beamModel.get());
                lidarInterval_ = config_.mode == EstimationMode::Paper ? config_.paperInterval : config_.gatedInterval;
                truth_.resize(static_cast<std::size_t>(sensors_.pattern->size()));
                readings_.resize(truth_.size());
                endpoints_.reserve(truth_.size());
            }
        }

        void EkfLocalizer::step(int stepIndex, const Pose &truePose, const Control &commanded, double dt,
                                std::mt19937_64 &rng)
        {
            ekf_.predict(commanded, dt, noise_);
            if (config_.usesGps() && stepIndex % config_.gpsInterval == 0)
                senseGps(truePose, rng);
            if (fusion_ && stepIndex % lidarInterval_ == 0)
                senseLidar(truePose, rng);
        }

        void EkfLocalizer::senseGps(const Pose &truePose, std::mt19937_64 &rng)
        {
            const double zx = truePose.x + gaussian(rng, config_.gpsSigma);
            const double zy = truePose.y + gaussian(rng, config_.gpsSigma);
            const Eigen::Vector2d z(zx, zy);
            // A fix far outside the belief, fix after fix: the belief has left the truth behind. A single one is
            // the chi^2 tail; widening on it would fuse that outlier with a wide covariance and move the mean.
            suspectFixes_ = ekf_.positionNis(z, config_.gpsSigma) > config_.recoveryGpsNis ? suspectFixes_ + 1 : 0;
            if (recovers() && suspectFixes_ >= config_.recoveryGpsFixes)
            {
                widen();
                suspectFixes_ = 0;
            }
            stats_.gpsNisSum += ekf_.updatePosition(z, config_.gpsSigma);
            ++stats_.gpsUpdates;
        }

        void EkfLocalizer::senseLidar(const Pose &truePose, std::mt19937_64 &rng)
        {
            const BeamPattern &pattern = *sensors_.pattern;
            sensors_.caster->scan(truePose, pattern, truth_.data());
            const double c = std::cos(truePose.theta);
            const double s = std::sin(truePose.theta);
            endpoints_.clear();
            for (int k = 0; k < pattern.size(); ++k)
            {
                const double z = sensors_.beamModel->sample(truth_[static_cast<std::size_t>(k)].range, rng);
                readings_[static_cast<std::size_t>(k)] = z;
                double dx, dy;
                RayCaster::beamDirection(c, s, pattern, k, dx, dy);
                endpoints_.push_back({truePose.x + z * dx, truePose.y + z * dy});
            }
            const LidarFusionReport report = fusion_->fuse(ekf_, readings_);
            ++stats_.lidarScans;
            stats_.beamsGated += report.gated;
            // Most usable beams rejected, scan after scan: the belief has left the truth behind.
            suspectScans_ = (report.usable >= 4 && 2 * report.gated >= report.usable) ? suspectScans_ + 1 : 0;
            if (recovers() && suspectScans_ >= config_.recoveryScans)
            {
                widen();
                suspectScans_ = 0;
            }
            if (report.fused > 0)
            {
                ++stats_.lidarUpdates;
                stats_.beamsFused += report.fused;
                stats_.lidarNisSum += report.nis;
                stats_.lidarNisDof += report.fused;
            }
        }

        void EkfLocalizer::widen()
        {
            const double g = config_.gpsSigma * config_.gpsSigma;
            ekf_.inflate(Eigen::Vector3d(g, g, config_.recoveryHeadingVariance).asDiagonal());
            ++stats_.recoveries;
        }

        LocalizerFactory makeLocalizerFactory(const EstimationConfig &config, const OccupancyGrid &planningGrid,
                                              const ActuationNoise &noise)
        {
            if (config.mode == EstimationMode::Off)
            {
                validate(config, "estimation");
                return [](int, const Pose &start) -> std::unique_ptr<Localizer>
                { return std::make_unique<TruthLocalizer>(start); };
            }
            SensorSuite sensors = makeSensorSuite(config, planningGrid);
            return [config, sensors, noise](int, const Pose &start) -> std::unique_ptr<Localizer>
            { return std::make_unique<EkfLocalizer>(start, config, sensors, noise); };
        }

        LocalizerFactory scenarioLocalizerFactory(const World &world, std::optional<EstimationMode> mode)
        {
            const Scenario &sc = world.scenario;
            EstimationConfig config = fromYaml(sc.estimation, sc.source);
            if (mode)
                config.mode = *mode;
            return makeLocalizerFactory(config, world.planning, sc.noise);
        }
    }  // namespace estimation
}  // namespace fleet
