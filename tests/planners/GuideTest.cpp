// LaCAM's guide paths (planners/lacam/Guide.h): every guide path is a shortest path (checked cell by cell against
// the grid and an independent BFS), and the agent planned last in a round meets the fewest other guide paths,
// against a brute-force enumeration of all its shortest paths; LaCAM and LNS with guides still solve what the
// brute-force oracle solves.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <limits>
#include <random>

#include "planners/lacam/Guide.h"
#include "planners/mapf/MapfInstance.h"
#include "tests/planners/support/MapfInstances.h"
#include "tests/planners/support/PlanValidator.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    /** Steps at which \e path shares a cell with one of \e others at the same step (each other path counted). */
    long meetings(const std::vector<Cell> &path, const std::vector<std::vector<Cell>> &others)
    {
        long n = 0;
        for (const auto &o : others)
            for (std::size_t t = 0; t < path.size() && t < o.size(); ++t)
                n += path[t] == o[t] ? 1 : 0;
        return n;
    }

    /** The fewest meetings over all shortest paths from \e from to \e to, by enumerating them. */
    long fewestMeetings(const OccupancyGrid &grid, Cell from, Cell to, const std::vector<std::vector<Cell>> &others)
    {
        long best = std::numeric_limits<long>::max();
        std::vector<Cell> path = {from};
        std::function<void()> extend = [&]
        {
            const Cell c = path.back();
            if (c == to)
            {
                best = std::min(best, meetings(path, others));
                return;
            }
            const int left = test::bfsDistance(grid, c, to);
            for (const Cell d : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}})
                if (grid.inBounds(d) && grid.free(d) && test::bfsDistance(grid, d, to) == left - 1)
                {
                    path.push_back(d);
                    extend();
                    path.pop_back();
                }
        };
        extend();
        return best;
    }
}  // namespace

TEST(Guides, ShortestPathsMeetingTheFewestOthersOnRandomTinyGrids)
{
    std::mt19937_64 rng(20261217);
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        const int agents = 2 + trial % 4;
        const MapfProblem p = test::randomTiny(rng, 5 + trial % 2, 4, agents, 3);
        const MapfInstance inst = makeInstance(p.grid, p.starts, p.goals);
        SplitMix64 guideRng(static_cast<std::uint64_t>(trial));
        const Guides guides(inst, 1, guideRng, {});
        ASSERT_FALSE(guides.stopped());
        std::vector<std::vector<Cell>> cells;
        bool allReachable = true;
        for (std::size_t a = 0; a < p.starts.size(); ++a)
        {
            const int shortest = test::bfsDistance(p.grid, p.starts[a], p.goals[a]);
            const CellPath &g = guides.path(static_cast<int>(a));
            cells.emplace_back();
            if (shortest < 0)
            {
                EXPECT_TRUE(g.empty()) << "trial " << trial << " agent " << a;
                allReachable = false;
                continue;
            }
            ASSERT_EQ(static_cast<int>(g.size()), shortest + 1) << "trial " << trial << " agent " << a;
            for (std::size_t t = 0; t < g.size(); ++t)
            {
                const Cell c = inst.graph->cell(g[t]);
                EXPECT_TRUE(p.grid.free(c));
                if (t > 0)
                {
                    const Cell b = cells.back().back();
                    EXPECT_EQ(std::abs(b.x - c.x) + std::abs(b.y - c.y), 1) << "trial " << trial << " agent " << a;
                    EXPECT_EQ(guides.next(static_cast<int>(a), g[t - 1]), g[t]) << "trial " << trial;
                }
                cells.back().push_back(c);
            }
            EXPECT_EQ(cells.back().front(), p.starts[a]);
            EXPECT_EQ(cells.back().back(), p.goals[a]);
            EXPECT_EQ(guides.next(static_cast<int>(a), g.back()), -1) << "the goal has no next cell";
        }
        if (!allReachable)
            continue;
        // In one round the last agent is planned against the final guide paths of all the others.
        const std::size_t last = p.starts.size() - 1;
        std::vector<std::vector<Cell>> others(cells.begin(), cells.begin() + static_cast<long>(last));
        EXPECT_EQ(meetings(cells[last], others), fewestMeetings(p.grid, p.starts[last], p.goals[last], others))
            << "trial " << trial;
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(Guides, LaCAMAndLNSWithGuidesAgreeWithBruteForceOnRandomTinyInstances)
{
    std::mt19937_64 rng(91);
    int solved = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        const MapfProblem p = test::randomTiny(rng, 4, 3, 2 + trial % 2, 1 + trial % 3);
        const auto oracle = test::bruteForceSoc(p.grid, p.starts, p.goals, 4);
        if (!oracle)
            continue;
        ++solved;
        const MapfResult lacam =
            test::solveChecked("LaCAM", p, {{"anytime", "0"}, {"guide", "2"}, {"seed", std::to_string(trial)}}, 30.0);
        ASSERT_TRUE(lacam.solved()) << "trial " << trial << ": " << lacam.message;
        EXPECT_GE(lacam.sumOfCosts, *oracle) << "trial " << trial;
        const MapfResult lns = test::solveChecked(
            "LNS", p, {{"anytime", "0"}, {"iterations", "30"}, {"guide", "3"}, {"seed", std::to_string(trial)}}, 30.0);
        ASSERT_TRUE(lns.solved()) << "trial " << trial << ": " << lns.message;
        EXPECT_GE(lns.sumOfCosts, *oracle) << "trial " << trial;
    }
    EXPECT_GT(solved, 20);
}
