/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_PRIORITIZED_PRIORITIZEDPLANNING_
#define FLEET_PLANNERS_PRIORITIZED_PRIORITIZEDPLANNING_

#include <cstddef>
#include <functional>
#include <vector>

#include "planners/mapf/JointPlanner.h"

namespace fleet
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(PrioritizedPlanning);

        /** \brief How one prioritized pass over a given order of agents ended. */
        struct PrioritizedPass
        {
            JointSearchResult::Outcome outcome{JointSearchResult::Exhausted};
            std::vector<CellPath> paths;  ///< per agent (instance order); complete when Solved
            int failedAgent{-1};          ///< the agent that found no path (Exhausted)
            long expanded{0};             ///< low-level states expanded
        };

        /** \brief Plans the agents of \e order one after the other (agents not in \e order are not planned),
            each against the paths of those before it, by SIPP on a SafeIntervalTable (\e sipp) or by space-time
            A* on a ReservationTable. \e window >= 0: conflicts resolved only at steps 0 .. window (see
            SafeIntervalTable); the space-time A* low level has no window, so \e window needs \e sipp. */
        PrioritizedPass planInOrder(const MapfInstance &instance, const std::vector<std::size_t> &order, bool sipp,
                                    int window, const std::function<bool()> &stop);

        /**
           @anchor PrioritizedPlanning
           @par Short description
           Prioritized planning (Erdmann and Lozano-Perez 1987; Silver 2005, "Cooperative pathfinding"): agents are
           planned one at a time in a priority order, each against the paths of the agents planned before it:
           their cells, their moves (no swaps) and their goals, held forever; an agent may finish on its goal only
           after every earlier agent has passed it for the last time. The low level is SIPP (safe interval path
           planning, Phillips and Likhachev, ICRA 2011; `sipp=1`, the default) on a SafeIntervalTable, whose memory
           grows with the reserved steps, or space-time A* (spaceTimeAStar, the CBS low level; `sipp=0`) on a
           ReservationTable; both give each agent its shortest path against the reserved ones. Plans are free of
           vertex and swap conflicts by construction. Incomplete: when an agent finds no path, the planner tries
           another order (`restarts` times: the failed agent first, the rest shuffled by the seeded generator), then
           stops with ABORT (and says which agent). With `window` = W > 0 (rolling-horizon planning, RHCR, Li et al.
           AAAI 2021) conflicts are resolved only at steps 0 .. W, and each path continues as the agent's shortest
           path from there: the plan is conflict-free within the window only (sipp=1 only). Progress: "high level
           expanded" counts the agents planned, "low level expanded" the states expanded.
           @par Parameters
           \c order: 0 = instance order, 1 = longest BFS distance first, 2 = shortest first. \c sipp (0/1, 1).
           \c restarts: further orders tried after a failure (0 .. 1,000,000; 0). \c seed: the shuffles' generator.
           \c window: 0 = no window, W > 0 = conflicts resolved at steps 0 .. W.
           @par External documentation
           D. Silver, Cooperative Pathfinding, AIIDE 2005. M. Erdmann, T. Lozano-Perez, On multiple moving objects,
           Algorithmica 2(1), 1987, DOI 10.1007/BF01840371. M. Phillips, M. Likhachev, SIPP: Safe Interval Path
           Planning for Dynamic Environments, ICRA 2011. J. Li, A. Tinka, S. Kiesel, J. W. Durham, T. K. S. Kumar,
           S. Koenig, Lifelong Multi-Agent Path Finding in Large-Scale Warehouses, AAAI 2021.
        */
        class PrioritizedPlanning : public JointPlanner
        {
        public:
            explicit PrioritizedPlanning(const ob::SpaceInformationPtr &si);

            void clear() override;

            /** \brief 0 = instance order, 1 = longest distance first, 2 = shortest first. */
            void setOrder(int order);
            int getOrder() const
            {
                return order_;
            }
            void setSipp(bool v);
            bool getSipp() const
            {
                return sipp_;
            }
            void setRestarts(int n);
            int getRestarts() const
            {
                return restarts_;
            }
            void setSeed(unsigned int seed)
            {
                seed_ = seed;
            }
            unsigned int getSeed() const
            {
                return seed_;
            }
            /** \brief 0 = no window; W > 0: conflicts resolved only at steps 0 .. W (needs sipp). */
            void setWindow(int w);
            int getWindow() const
            {
                return window_;
            }
            /** \brief Index of the agent that found no path in the last run, or -1. */
            int getFailedAgent() const
            {
                return failedAgent_;
            }

        protected:
            JointSearchResult solveInstance(const MapfInstance &instance, const std::function<bool()> &stop) override;

        private:
            int order_{0};
            bool sipp_{true};
            int restarts_{0};
            unsigned int seed_{0};
            int window_{0};
            int failedAgent_{-1};
        };
    }  // namespace planners
}  // namespace fleet

#endif
