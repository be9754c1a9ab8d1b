/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_ECBS_ECBS_
#define FLEET_PLANNERS_ECBS_ECBS_

#include "planners/mapf/JointPlanner.h"

namespace fleet
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(ECBS);

        /**
           @anchor ECBS
           @par Short description
           Enhanced Conflict-Based Search over a JointGridStateSpace: CBS with focal search at both levels and one
           suboptimality factor `w` (parameter, >= 1). The sum of costs is at most w times the optimum of
           docs/mapf-model.md §1; complete on solvable instances. The low level prefers, among paths within w of the
           agent's optimum, those with the fewest conflicts with the other agents' paths; the high level prefers,
           among nodes within w of the lowest lower bound, those with the fewest conflicts. `window` (0 = none;
           W > 0: conflicts resolved only at steps 0 .. W, RHCR, Li et al. AAAI 2021; paths may conflict later).
           @par External documentation
           M. Barer, G. Sharon, R. Stern, A. Felner, Suboptimal Variants of the Conflict-Based Search Algorithm for
           the Multi-Agent Pathfinding Problem, SoCS 2014.
        */
        class ECBS : public JointPlanner
        {
        public:
            explicit ECBS(const ob::SpaceInformationPtr &si);

            void setW(double w);
            double getW() const
            {
                return w_;
            }

            /** \brief Adopt a child's path that costs no more and has fewer conflicts instead of branching. */
            void setBypass(bool v)
            {
                bypass_ = v;
            }
            bool getBypass() const
            {
                return bypass_;
            }
            /** \brief 0 = no window; W > 0: conflicts resolved only at steps 0 .. W (RHCR). */
            void setWindow(int w);
            int getWindow() const
            {
                return window_;
            }

        protected:
            JointSearchResult solveInstance(const MapfInstance &instance, const std::function<bool()> &stop) override;

        private:
            double w_{1.2};
            bool bypass_{true};
            int window_{0};
            std::atomic<long> lowerBound_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
