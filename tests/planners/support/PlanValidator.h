// An independent MAPF plan validator and brute-force oracle for the planner tests. Shares no code with planners/:
// its own BFS, its own conflict checks, its own joint-space search (docs/mapf-model.md §3).
#ifndef FLEET_TESTS_PLANNERS_SUPPORT_PLANVALIDATOR_
#define FLEET_TESTS_PLANNERS_SUPPORT_PLANVALIDATOR_

#include <optional>
#include <string>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    namespace test
    {
        struct Verdict
        {
            bool valid{false};
            std::string error;
            long soc{0};
            long makespan{0};
        };

        /** \brief Validates \e paths (one cell per step; a shorter path holds its last cell) for agents going from
            starts[i] to goals[i] on \e grid: expands, drops trailing goal repeats (c_i = length - 1), checks
            start, goal, free cells, 4-neighbour moves or waits, distinct cells at every step with finished agents
            held on their goals, and no swap. \e window >= 0: conflicts are looked for only at steps 0 .. window
            (vertex) and on moves that end by step window (swap). */
        Verdict validatePlan(const OccupancyGrid &grid, const std::vector<Cell> &starts, const std::vector<Cell> &goals,
                             const std::vector<std::vector<Cell>> &paths, long window = -1);

        /** \brief 4-connected BFS distance, -1 when unreachable. */
        int bfsDistance(const OccupancyGrid &grid, Cell from, Cell to);

        /** \brief Optimal sum of costs (mapf.md §1) by uniform-cost search over joint states (positions plus, per
           agent, the steps it has waited on its goal and not yet paid for). An agent that has waited on its goal more
           than \e maxUnpaidWait steps stays there, and costs above \e maxCost are not explored. nullopt: no solution
           within those limits. For tiny instances only. */
        std::optional<long> bruteForceSoc(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                          const std::vector<Cell> &goals, int maxUnpaidWait = 6, long maxCost = 60);
    }  // namespace test
}  // namespace fleet

#endif
