/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PRIORITIZED_PRIORITIZEDPLANNING_
#define FLEET_PLANNERS_PRIORITIZED_PRIORITIZEDPLANNING_

#include <atomic>
#include <string>

#include "planners/PlannerIncludes.h"

namespace fleet
{
    namespace planners
    {
        /**
           @anchor PrioritizedPlanning
           @par Short description
           Prioritized planning (Erdmann and Lozano-Perez 1987; Silver 2005, "Cooperative pathfinding"): agents are
           planned one at a time in a fixed priority order, each by space-time A* against the cells, moves and goals
           (held forever) of the agents planned before it, and an agent may finish on its goal only after every
           earlier agent has passed it for the last time. Plans are therefore free of vertex and swap conflicts by
           construction. Incomplete: when an agent finds no path, the planner stops with ABORT (and says which
           agent), without trying another order.
           @par Parameters
           \c order: 0 = instance order, 1 = longest BFS distance first, 2 = shortest first.
           @par External documentation
           D. Silver, Cooperative Pathfinding, AIIDE 2005. M. Erdmann, T. Lozano-Perez, On multiple moving objects,
           Algorithmica 2(1), 1987, DOI 10.1007/BF01840371.
        */
        class PrioritizedPlanning : public ob::Planner
        {
        public:
            explicit PrioritizedPlanning(const ob::SpaceInformationPtr &si);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ob::PlannerData &data) const override;

            /** \brief 0 = instance order, 1 = longest distance first, 2 = shortest first. */
            void setOrder(int order);
            int getOrder() const
            {
                return order_;
            }
            /** \brief Index of the agent that found no path in the last run, or -1. */
            int getFailedAgent() const
            {
                return failedAgent_;
            }

        private:
            int order_{0};
            int failedAgent_{-1};
            std::atomic<long> lowExpanded_{0};
            std::atomic<long> planned_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
