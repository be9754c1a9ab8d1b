/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_ECBS_ECBS_
#define FLEET_PLANNERS_ECBS_ECBS_

#include "planners/ecbs/EcbsSearch.h"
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
           agent's optimum, those with the fewest conflicts with the other agents' paths; the high level expands only
           nodes whose cost is within w of the lowest lower bound, preferring those with few conflicts. `window` (0 =
           none; W > 0: conflicts resolved only at steps 0 .. W, RHCR, Li et al. AAAI 2021; paths may conflict later).
           `high_level`: `eecbs` (default) selects the next constraint-tree node by explicit estimation search as in
           EECBS: CLEANUP ordered by the lower bound, OPEN by an estimated cost f^ = cost + c * conflicts, FOCAL
           (f^ within w of the least f^) by the number of conflicts; the FOCAL top is expanded when its cost is
           within w of the least lower bound, else the OPEN top if it is, else the CLEANUP top; c is corrected
           online from the one-step errors of the lower bound and of the number of conflicts at each expansion.
           `focal` is the focal high level of Barer et al. (FOCAL = nodes of cost within w of the least lower
           bound, by conflicts). Both keep the bound w.
           @par External documentation
           M. Barer, G. Sharon, R. Stern, A. Felner, Suboptimal Variants of the Conflict-Based Search Algorithm for
           the Multi-Agent Pathfinding Problem, SoCS 2014. \n J. Li, W. Ruml, S. Koenig, EECBS: A Bounded-Suboptimal
           Search for Multi-Agent Path Finding, AAAI 2021. \n J. Thayer, W. Ruml, Bounded Suboptimal Search: A Direct
           Approach Using Inadmissible Estimates, IJCAI 2011.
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
            /** \brief "focal": focal search at the high level (Barer et al. 2014); "eecbs": explicit estimation
                search with online-corrected cost and distance-to-go estimates (Li, Ruml, Koenig, AAAI 2021). */
            void setHighLevel(const std::string &h);
            std::string getHighLevel() const
            {
                return highLevel_ == EcbsHighLevel::Focal ? "focal" : "eecbs";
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
            EcbsHighLevel highLevel_{EcbsHighLevel::ExplicitEstimation};
            std::atomic<long> lowerBound_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
