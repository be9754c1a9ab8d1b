/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_GRIDSEARCH_
#define FLEET_PLANNERS_SEARCH_GRIDSEARCH_

#include <functional>
#include <optional>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Outcome of a single-agent grid search. */
        enum class GridSearchStatus
        {
            Found,
            InvalidStart,  ///< start outside the grid or blocked
            InvalidGoal,   ///< goal outside the grid or blocked
            Unreachable,   ///< the search exhausted the start's component without reaching the goal
            Stopped        ///< the stop callback returned true
        };

        struct GridSearchResult
        {
            GridSearchStatus status{GridSearchStatus::Unreachable};
            std::vector<Cell> path;  ///< start ... goal, one 4-connected move per entry (when Found)
            long expanded{0};        ///< states taken from the open list and expanded
        };

        /** \brief 4-connected A* on \e grid with the Manhattan heuristic (admissible and consistent; every move
            costs 1), for paper §III-E and the greedy baseline of §IV-B.1 (Hart, Nilsson, Raphael 1968).
            Deterministic: the open list orders by f, then larger g, then insertion order, and neighbours are
            generated in OccupancyGrid::freeNeighbours order. \e stop is polled every 256 expansions. A \e weight
            above 1 gives weighted A* (f = g + weight * h), whose paths cost at most weight times the optimum. */
        GridSearchResult gridAStarSearch(const OccupancyGrid &grid, const Cell &start, const Cell &goal,
                                         const std::function<bool()> &stop = {}, double weight = 1.0);

        /** \brief Shortest 4-connected path from \e start to \e goal (both included), or nullopt when either is
            blocked or the goal cannot be reached. \e expanded, when given, receives the expansion count. */
        std::optional<std::vector<Cell>> gridAStar(const OccupancyGrid &grid, const Cell &start, const Cell &goal,
                                                   long *expanded = nullptr);
    }  // namespace planners
}  // namespace fleet

#endif
