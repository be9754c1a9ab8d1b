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
            that stays as wide). */
        class NarrowingLocalizer : public Localizer
        {
        public:
            NarrowingLocalizer(const Pose &start, double sdX0, double sdY0, double rate)
                : sdX_(sdX0), sdY_(sdY0), rate_(rate)
            {
                set(start);
            }
            void step(int, const Pose &truePose, const Control &, double, std::mt19937_64 &) override
            {
                sdX_ = std::max(0.0, sdX_ - rate_);
                sdY_ = std::max(0.0, sdY_ - rate_);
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
                belief_.covariance = Eigen::Vector3d(sdX_ * sdX_, sdY_ * sdY_, 1e-6).asDiagonal();
            }
            double sdX_, sdY_, rate_;
            Belief belief_;
        };
    }  // namespace test
}  // namespace fleet

#endif
