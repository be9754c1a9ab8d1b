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
        /** \brief How a MAPF search over a whole instance ended (what JointPlanner::solveInstance returns). */
        struct JointSearchResult
        {
            enum Outcome
            {
                Solved,     ///< \e paths is a plan
                Stopped,    ///< the termination condition fired
                Exhausted,  ///< complete planners: proved unsolvable; incomplete ones: gave up
            };
            Outcome outcome{Exhausted};
            /** \brief With Exhausted: the search gave up without a proof although the planner is registered as
                complete (a configuration that is not, e.g. LNS from a prioritized initial plan). */
            bool gaveUp{false};
            /** \brief With Exhausted: why, in words (e.g. the agent that found no path), or empty. */
            std::string reason;
            /** \brief Per agent (instance order), cell indices of instance.graph, index = time step, from the start
                at t = 0 to the goal at the agent's last arrival (no trailing waits on the goal). */
            std::vector<CellPath> paths;
        };

        /** \brief Base of every fleet planner over a JointGridStateSpace (one OMPL problem = one MAPF instance, see
            JointGridStateSpace and docs/new-planner.md). solve() reads the joint start (start state 0) and the
            goal cells (a JointGoal), runs the instance pre-check (checkInstance: INVALID_START for a blocked,
            outside or shared start; INVALID_GOAL for a blocked, shared or unreachable goal; ABORT for an instance
            proved unsolvable), builds the MapfInstance (grid graph and one BFS distance table per goal), calls
            solveInstance(), and adds the plan as one og::PathGeometric with one joint state per step t = 0 ..
            makespan. Statuses: EXACT_SOLUTION; TIMEOUT (ptc fired); ABORT (Exhausted: for a planner registered
            as complete this proves the instance unsolvable); INVALID_START / INVALID_GOAL (pre-check);
            UNRECOGNIZED_GOAL_TYPE (no JointGoal). Progress properties "high level expanded INTEGER" and "low level
            expanded INTEGER" (the atomics highLevelExpanded_ and lowLevelExpanded_, read by OMPL's progress
            thread and by solveMapf), plus "reported sum of costs INTEGER" and "makespan INTEGER" in getPlannerData
           after a solution. clear() resets them; a derived clear() must call JointPlanner::clear(). */
        class JointPlanner : public ob::Planner
        {
        public:
            JointPlanner(const ob::SpaceInformationPtr &si, const std::string &name);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ob::PlannerData &data) const override;

            /** \brief After a solve() that ended Exhausted (ABORT): whether it gave up without a proof
                (JointSearchResult::gaveUp) and why (JointSearchResult::reason, may be empty). */
            bool gaveUp() const
            {
                return gaveUp_;
            }
            const std::string &failureReason() const
            {
                return failureReason_;
            }

        protected:
            /** \brief Solves \e instance (already pre-checked, so starts and goals are free, distinct and each goal
                reachable from its start). Must poll \e stop (true once the termination condition fired) in every
                loop that can run long, and return Stopped soon after it turns true. Counts its work in
                highLevelExpanded_ and lowLevelExpanded_. */
            virtual JointSearchResult solveInstance(const MapfInstance &instance,
                                                    const std::function<bool()> &stop) = 0;

            /** \brief Declares the progress properties of an anytime planner: "best sum of costs INTEGER" (-1 before
                the first plan), "first solution time REAL" and "best solution time REAL" (seconds, -1 before), read
                from the given atomics (solveMapf reports "first solution time REAL" as first_solution_s). */
            void addAnytimeProgressProperties(const std::atomic<long> &bestSumOfCosts,
                                              const std::atomic<double> &firstSolutionSeconds,
                                              const std::atomic<double> &bestSolutionSeconds);

            std::atomic<long> highLevelExpanded_{0};
            std::atomic<long> lowLevelExpanded_{0};
            std::atomic<long> sumOfCosts_{-1};
            std::atomic<long> makespan_{-1};
            bool gaveUp_{false};
            std::string failureReason_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
