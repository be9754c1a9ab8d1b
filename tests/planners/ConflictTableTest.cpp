// ConflictTable against counts taken directly from the stored paths (random walks added and removed), and
// space-time searches sharing one workspace (its state table grown by a large search, then reused) against the
// same searches each with its own.
#include <gtest/gtest.h>

#include <random>

#include "planners/mapf/GridGraph.h"
#include "planners/search/ConflictTable.h"
#include "planners/search/SpaceTimeSearch.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    CellPath randomWalk(const OccupancyGrid &grid, std::mt19937_64 &rng, int length)
    {
        std::uniform_int_distribution<int> ux(0, grid.width() - 1), uy(0, grid.height() - 1), step(0, 4);
        CellPath p{uy(rng) * grid.width() + ux(rng)};
        for (int t = 0; t < length; ++t)
        {
            const int x = p.back() % grid.width(), y = p.back() / grid.width();
            const int moves[5][2] = {{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}};
            const int *m = moves[step(rng)];
            const int nx = x + m[0], ny = y + m[1];
            p.push_back(nx < 0 || ny < 0 || nx >= grid.width() || ny >= grid.height() ? p.back()
                                                                                      : ny * grid.width() + nx);
        }
        return p;
    }
}  // namespace

TEST(ConflictTable, CountsEqualThoseOfTheStoredPaths)
{
    const OccupancyGrid grid(5, 4);
    const GridGraph graph(grid);
    std::mt19937_64 rng(5);
    ConflictTable table(graph);
    std::vector<CellPath> stored;
    std::uniform_int_distribution<int> len(0, 12), coin(0, 2);
    for (int round = 0; round < 60; ++round)
    {
        if (!stored.empty() && coin(rng) == 0)
        {
            table.remove(stored.back());
            stored.pop_back();
        }
        else
        {
            // Distinct final cells: the table assumes pairwise distinct goals.
            CellPath p = randomWalk(grid, rng, len(rng));
            bool clash = false;
            for (const CellPath &q : stored)
                clash = clash || q.back() == p.back();
            if (clash)
                continue;
            table.add(p);
            stored.push_back(p);
        }
        int horizon = 0;
        for (const CellPath &q : stored)
            horizon = std::max(horizon, static_cast<int>(q.size()));
        EXPECT_EQ(table.horizon(), stored.empty() ? 0 : horizon);
        for (int cell = 0; cell < graph.cellCount(); ++cell)
            for (int t = 0; t < 16; ++t)
            {
                int vertex = 0, visitsAfter = 0;
                for (const CellPath &q : stored)
                {
                    const int last = static_cast<int>(q.size()) - 1;
                    vertex += (t < last && q[static_cast<std::size_t>(t)] == cell) || (t >= last && q.back() == cell);
                    for (int s = t + 1; s < last; ++s)
                        visitsAfter += q[static_cast<std::size_t>(s)] == cell;
                }
                ASSERT_EQ(table.vertex(cell, t), vertex) << "cell " << cell << " t " << t;
                ASSERT_EQ(table.visitsAfter(cell, t), visitsAfter) << "cell " << cell << " t " << t;
                for (int other = 0; other < graph.cellCount(); ++other)
                {
                    if (graph.direction(cell, other) < 0)
                        continue;
                    int swaps = 0;  // paths moving other -> cell between t and t + 1
                    for (const CellPath &q : stored)
                        swaps += t + 1 < static_cast<int>(q.size()) && q[static_cast<std::size_t>(t)] == other &&
                                 q[static_cast<std::size_t>(t) + 1] == cell;
                    ASSERT_EQ(table.swap(cell, other, t), swaps) << cell << " -> " << other << " t " << t;
                }
            }
    }
}

TEST(SpaceTimeSearch, SharedWorkspaceGivesTheSameResults)
{
    OccupancyGrid grid(40, 30);
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<int> ux(0, 39), uy(0, 29), ut(1, 60);
    for (int k = 0; k < 200; ++k)
        grid.setBlocked(ux(rng), uy(rng), true);
    const GridGraph graph(grid);
    ConflictTable avoid(graph);
    for (int k = 0; k < 6; ++k)
        avoid.add(randomWalk(grid, rng, 50));
    SpaceTimeWorkspace shared;
    int compared = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        const int start = graph.index({ux(rng), uy(rng)}), goal = graph.index({ux(rng), uy(rng)});
        if (!graph.free(start) || !graph.free(goal))
            continue;
        const std::vector<int> distances = graph.distancesFrom(goal);
        AgentConstraints constraints;
        // A late vertex constraint on the goal makes some searches visit many states (the table grows).
        constraints.addVertex(goal, trial % 3 == 0 ? 120 : ut(rng));
        for (int k = 0; k < 30; ++k)
            constraints.addVertex(graph.index({ux(rng), uy(rng)}), ut(rng));
        SpaceTimeQuery q;
        q.start = start;
        q.goal = goal;
        q.distances = &distances;
        q.constraints = &constraints;
        q.avoid = &avoid;
        for (const bool focal : {false, true})
        {
            const SpaceTimeResult own = focal ? spaceTimeFocal(graph, q, 1.3) : spaceTimeAStar(graph, q);
            q.workspace = &shared;
            const SpaceTimeResult reused = focal ? spaceTimeFocal(graph, q, 1.3) : spaceTimeAStar(graph, q);
            q.workspace = nullptr;
            EXPECT_EQ(own.found, reused.found);
            EXPECT_EQ(own.path, reused.path);
            EXPECT_EQ(own.conflicts, reused.conflicts);
            EXPECT_EQ(own.expanded, reused.expanded);
            compared += own.found ? 1 : 0;
        }
    }
    EXPECT_GT(compared, 20);
}
