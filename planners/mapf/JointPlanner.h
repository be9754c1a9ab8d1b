/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_MAPF_JOINTPLANNER_
#define FLEET_PLANNERS_MAPF_JOINTPLANNER_

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "planners/PlannerIncludes.h"
#include "planners/mapf/MapfInstance.h"

namespace fleet
{
    namespace planners
    {
        /** \brief How a MAPF search over a whole instance ended. */
        struct JointSearchResult
        {
            enum Outcome
            {
                Solved,
                Stopped,    ///< the termination condition fired
                Exhausted,  ///< the search space was exhausted: no solution (complete planners) / gave up
            };
            Outcome outcome{Exhausted};
            std::vector<CellPath> paths;  ///< per agent, index = time step, ending at the last arrival
        };

        /** \brief Base of fleet's planners over a JointGridStateSpace (one OMPL problem = one MAPF instance, see
            JointGridStateSpace): reads the joint start and the goal cells, runs the instance pre-check
            (checkInstance: INVALID_START / INVALID_GOAL / ABORT at once for provably unsolvable instances), calls
            solveInstance(), and adds the plan as one og::PathGeometric with one joint state per step t = 0 ..
            makespan. Statuses: EXACT_SOLUTION, TIMEOUT (ptc fired), ABORT (search exhausted). Progress
            properties "high level expanded INTEGER" and "low level expanded INTEGER" (atomics, read by OMPL's
            progress thread and by solveMapf), plus "sum of costs INTEGER" and "makespan INTEGER" in
            getPlannerData. */
        class JointPlanner : public ob::Planner
        {
        public:
            JointPlanner(const ob::SpaceInformationPtr &si, const std::string &name);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ob::PlannerData &data) const override;

        protected:
            /** \brief Solves \e instance (already pre-checked); polls \e stop. */
            virtual JointSearchResult solveInstance(const MapfInstance &instance,
                                                    const std::function<bool()> &stop) = 0;

            std::atomic<long> highLevelExpanded_{0};
            std::atomic<long> lowLevelExpanded_{0};
            std::atomic<long> sumOfCosts_{-1};
            std::atomic<long> makespan_{-1};
        };
    }  // namespace planners
}  // namespace fleet

#endif
