/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_SIPP_
#define FLEET_PLANNERS_SEARCH_SIPP_

#include <functional>
#include <limits>
#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        /** \brief One single-agent query against reserved paths: from \e start at t = 0 to \e goal, where it stays,
            with \e distances[c] = exact static distance from c to the goal (the heuristic; -1 = unreachable). */
        struct SippQuery
        {
            int start{0};
            int goal{0};
            const std::vector<int> *distances{nullptr};
            const SafeIntervalTable *reservations{nullptr};
            /** \brief Paths costing more are not wanted: states with f above it are pruned (found = false then
                means no path within the limit). */
            int costLimit{std::numeric_limits<int>::max()};
        };

        /** \brief Safe interval path planning (Phillips and Likhachev, ICRA 2011) on the 4-connected grid graph with
            unit steps: A* over (cell, safe interval) states, each reached at its earliest arrival (waiting is free
            inside an interval), moves into a neighbour's interval at the first departure that leaves both
            intervals safe and does not swap with a reserved move. The agent finishes on its goal's last, unbounded
            interval. f = max(t + distance, start of the goal's unbounded interval); ties go to earlier arrivals. The
            path's cost is optimal against the reservations (the same as spaceTimeAStar's under the equivalent
            ReservationTable), and the search is finite: an unsolvable query ends with found = false. Memory
            grows with the states visited, which are at most the safe intervals. \e stop is polled every 128
            expansions. */
        SpaceTimeResult sipp(const GridGraph &graph, const SippQuery &query, const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
