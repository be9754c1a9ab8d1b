#ifndef FLEET_TESTS_SUPPORT_NARROWINGLOCALIZER_
#define FLEET_TESTS_SUPPORT_NARROWINGLOCALIZER_

#include <algorithm>

#include "core/Localizer.h"

namespace fleet
{
    namespace test
    {
        /** \brief The true pose as the belief's mean, with position standard deviations along x and y that start at
            \e sdX0 and \e sdY0 and narrow by \e rate per step (a filter settling after its start; rate 0: a belief
            that stays as wide), and a heading standard deviation that starts at \e sdTheta0 and narrows alike, to
            no less than 0.001 rad. */
        class NarrowingLocalizer : public Localizer
        {
        public:
            NarrowingLocalizer(const Pose &start, double sdX0, double sdY0, double rate, double sdTheta0 = 0.001)
                : sdX_(sdX0), sdY_(sdY0), sdTheta_(sdTheta0), rate_(rate)
            {
                set(start);
            }
            void step(int, const Pose &truePose, const Control &, double, std::mt19937_64 &) override
            {
                sdX_ = std::max(0.0, sdX_ - rate_);
                sdY_ = std::max(0.0, sdY_ - rate_);
                sdTheta_ = std::max(0.001, sdTheta_ - rate_);
                set(truePose);
            }
            Belief belief() const override
            {
                return belief_;
            }

        private:
            void set(const Pose &p)
            {
                belief_.mean = {p.x, p.y, p.theta};
                belief_.covariance = Eigen::Vector3d(sdX_ * sdX_, sdY_ * sdY_, sdTheta_ * sdTheta_).asDiagonal();
            }
            double sdX_, sdY_, sdTheta_, rate_;
            Belief belief_;
        };
    }  // namespace test
}  // namespace fleet

#endif
