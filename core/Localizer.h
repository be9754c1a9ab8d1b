#ifndef FLEET_CORE_LOCALIZER_
#define FLEET_CORE_LOCALIZER_

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "core/Grid.h"
#include "core/Pose.h"

namespace fleet
{
    /** \brief A robot's Gaussian belief N(mu, P) over its pose, eq. (18). */
    struct Belief
    {
        Eigen::Vector3d mean{Eigen::Vector3d::Zero()};
        Eigen::Matrix3d covariance{Eigen::Matrix3d::Zero()};

        Pose pose() const
        {
            return {mean.x(), mean.y(), mean.z()};
        }
    };

    /** \brief What a robot's controller steers by. The episode loop calls step() once per simulation step,
        after the true motion, with the control that was commanded; the localizer may sense the world from the
        true pose (GPS fixes, LiDAR scans) but exposes only its belief. The simulator keeps the truth. */
    class Localizer
    {
    public:
        virtual ~Localizer() = default;
        /** \brief Advance one step of \e dt: predict with \e commanded, then fuse whatever the sensors give at
            \e stepIndex. Draws come from \e rng (the episode's sensor generator). Throws RuntimeFailure when the
            filter would go non-finite. */
        virtual void step(int stepIndex, const Pose &truePose, const Control &commanded, double dt,
                          std::mt19937_64 &rng) = 0;
        virtual Belief belief() const = 0;
        /** \brief End points of the last LiDAR scan, for figures (empty without LiDAR). */
        virtual std::vector<Vec2> lastScanEndpoints() const
        {
            return {};
        }
    };

    /** \brief Perfect localization: the belief is the true pose with zero covariance (estimation off). */
    class TruthLocalizer : public Localizer
    {
    public:
        explicit TruthLocalizer(const Pose &start)
        {
            belief_.mean = {start.x, start.y, start.theta};
        }
        void step(int, const Pose &truePose, const Control &, double, std::mt19937_64 &) override
        {
            belief_.mean = {truePose.x, truePose.y, truePose.theta};
        }
        Belief belief() const override
        {
            return belief_;
        }

    private:
        Belief belief_;
    };

    /** \brief Makes robot \e robot's localizer, given its start pose. */
    using LocalizerFactory = std::function<std::unique_ptr<Localizer>(int robot, const Pose &start)>;
}  // namespace fleet

#endif
