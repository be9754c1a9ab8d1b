/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_MAPF_MAPFINSTANCE_
#define FLEET_PLANNERS_MAPF_MAPFINSTANCE_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/mapf/GridGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A MAPF instance as the searches see it: the grid graph, starts and goals as cell indices, and one
            BFS distance table per goal (the exact single-agent heuristic, computed once and shared by every
            node of a CBS or ECBS search; docs/mapf-model.md §7). */
        struct MapfInstance
        {
            std::shared_ptr<const GridGraph> graph;
            std::vector<int> starts;
            std::vector<int> goals;
            std::vector<std::vector<int>> distanceToGoal;  ///< [agent][cell], -1 = unreachable

            std::size_t agentCount() const
            {
                return starts.size();
            }
            int distance(std::size_t agent, int cell) const
            {
                return distanceToGoal[agent][static_cast<std::size_t>(cell)];
            }
        };

        /** \brief What the cheap pre-check found. */
        struct InstanceVerdict
        {
            enum Kind
            {
                Plausible,     ///< nothing found; the search decides
                InvalidStart,  ///< a start blocked, outside the grid, or shared
                InvalidGoal,   ///< a goal blocked, outside the grid, shared, or unreachable from its start
                Unsolvable,    ///< proved unsolvable otherwise (agents that must pass each other in a corridor)
                Stopped        ///< \e stop fired before the check was done: nothing is known
            };
            Kind kind{Plausible};
            std::string reason;
        };

        /** \brief Builds the instance (distance tables included) from cells on \e grid. Does not check it. \e stop,
            when given, is polled before each distance table; once it fires the instance is returned with fewer
            goals and tables than starts. */
        MapfInstance makeInstance(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                  const std::vector<Cell> &goals, const std::function<bool()> &stop = {});

        /** \brief Cheap proofs of unsolvability, so that complete searches (which never end on an unsolvable
            instance: libMRP issues 44, 46) return at once: blocked, shared or unreachable starts and goals; and
            agents in a component of the free space that is a simple path (no branching, no cycle) whose order
            along it would have to change, which no sequence of moves without swaps can do. \e stop, when given, is
            polled before the check and once per agent in each of its passes; once it fires the verdict is Stopped. */
        InstanceVerdict checkInstance(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                      const std::vector<Cell> &goals, const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
