/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_SIPPS_
#define FLEET_PLANNERS_SEARCH_SIPPS_

#include <functional>
#include <limits>
#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        /** \brief One single-agent query against paths that are soft obstacles: from \e start at t = 0 to \e goal,
            where it stays, with \e distances[c] = exact static distance from c to the goal (-1 = unreachable). */
        struct SippsQuery
        {
            int start{0};
            int goal{0};
            const std::vector<int> *distances{nullptr};
            /** \brief The other agents' paths: nothing they claim is forbidden, every claim met costs a collision. */
            const SafeIntervalTable *obstacles{nullptr};
            /** \brief Paths costing more are not considered (states with t + distance above it are pruned). */
            int costLimit{std::numeric_limits<int>::max()};
            SippWorkspace *workspace{nullptr};  ///< optional; speeds up repeated searches
        };

        /** \brief Safe interval path planning with soft constraints, the low level of MAPF-LNS2 (Li, Chen, Harabor,
            Stuckey, Koenig, "MAPF-LNS2: Fast Repairing for Multi-Agent Path Finding via Large Neighborhood Search",
            AAAI 2022): the time line of every cell is cut into its safe intervals and the runs of steps between them
            that other paths claim (soft intervals), and a best-first search over (cell, interval) states finds, among
            paths costing at most \e costLimit, one with the fewest collisions, then the lowest cost. A collision, as
            in MAPF-LNS2, is an entry into a soft interval (however long the agent stays in it), a move that swaps
            with a claimed move, and, after the arrival, every soft interval of the goal that the agent, staying
            there, sits through. The priority is (collisions, t + distance); a state keeps every arrival not dominated
            by another with no more collisions and no later time (waiting inside an interval is free), so the answer
            is exact for that count: the fewest collisions, then the lowest cost among them (a test checks it against
            a search of the time-expanded graph). found = false only when no path within the limit exists that ends
            on a goal no other path holds for ever. \e stop is polled every 128 expansions. */
        SpaceTimeResult sipps(const GridGraph &graph, const SippsQuery &query, const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
