// SIPP (planners/search/Sipp.h) against space-time A* (the independent oracle here: another search over another
// state space) under the same reserved paths, unbounded, bounded at and below the optimum, and with a workspace
// shared by the searches; the safe interval table's bookkeeping, with and without a window.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "planners/mapf/GridGraph.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/search/ReservationTable.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"
#include "planners/search/SpaceTimeSearch.h"
#include "tests/planners/support/MapfInstances.h"
#include "tests/planners/support/PlanValidator.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    std::vector<std::vector<Cell>> toCells(const GridGraph &g, const std::vector<CellPath> &paths)
    {
        std::vector<std::vector<Cell>> out;
        for (const auto &p : paths)
        {
            out.emplace_back();
            for (int c : p)
                out.back().push_back(g.cell(c));
        }
        return out;
    }

    /** Plans the agents of \e p in a random order; each agent by SIPP and by space-time A* against the same
        reserved paths (SIPP's, so both see the same obstacles): same existence, same cost. The SIPP plan of the
        agents planned so far must pass the validator. Returns the number of agents compared. */
    int compareOnInstance(const MapfProblem &p, std::mt19937_64 &rng)
    {
        const MapfInstance inst = makeInstance(p.grid, p.starts, p.goals);
        std::vector<std::size_t> order(p.starts.size());
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), rng);
        SafeIntervalTable intervals(inst.graph->cellCount());
        ReservationTable reservations;
        SippWorkspace workspace;
        std::vector<Cell> starts, goals;
        std::vector<CellPath> planned;
        int compared = 0;
        for (const std::size_t a : order)
        {
            if (inst.distance(a, inst.starts[a]) < 0)
                continue;
            SippQuery sq{inst.starts[a], inst.goals[a], &inst.distanceToGoal[a], &intervals};
            const SpaceTimeResult s = sipp(*inst.graph, sq);
            SpaceTimeQuery aq;
            aq.start = inst.starts[a];
            aq.goal = inst.goals[a];
            aq.distances = &inst.distanceToGoal[a];
            aq.constraints = &reservations.constraints();
            const SpaceTimeResult r = spaceTimeAStar(*inst.graph, aq);
            EXPECT_EQ(s.found, r.found) << "agent " << a;
            ++compared;
            if (!s.found || !r.found)
                return compared;
            EXPECT_EQ(s.path.size(), r.path.size()) << "agent " << a << ": SIPP and space-time A* costs differ";
            // Bounded by the optimum (space-time A*'s cost) it still finds a path of that cost; bounded below it,
            // none. A workspace shared by all the searches gives the same answers.
            const int optimum = static_cast<int>(r.path.size()) - 1;
            SippQuery bounded = sq;
            bounded.workspace = &workspace;
            bounded.costLimit = optimum;
            const SpaceTimeResult atLimit = sipp(*inst.graph, bounded);
            EXPECT_TRUE(atLimit.found) << "agent " << a << ": no path within the optimal cost " << optimum;
            EXPECT_EQ(atLimit.path.size(), r.path.size()) << "agent " << a;
            bounded.costLimit = optimum - 1;
            EXPECT_FALSE(sipp(*inst.graph, bounded).found) << "agent " << a << ": a path below the optimum";
            bounded.costLimit = std::numeric_limits<int>::max();
            EXPECT_EQ(sipp(*inst.graph, bounded).path.size(), r.path.size()) << "agent " << a;
            intervals.reserve(s.path);
            reservations.reserve(s.path);
            planned.push_back(s.path);
            starts.push_back(p.starts[a]);
            goals.push_back(p.goals[a]);
            const test::Verdict v = test::validatePlan(p.grid, starts, goals, toCells(*inst.graph, planned));
            EXPECT_TRUE(v.valid) << v.error;
            if (!v.valid)
                return compared;
        }
        return compared;
    }
}  // namespace

TEST(Sipp, SameCostsAsSpaceTimeAStarOnRandomTinyInstances)
{
    std::mt19937_64 rng(20261217);
    int compared = 0;
    for (int round = 0; round < 300; ++round)
    {
        const int w = 3 + static_cast<int>(rng() % 5), h = 2 + static_cast<int>(rng() % 4);
        const int agents = 2 + static_cast<int>(rng() % 5);
        const int obstacles = static_cast<int>(rng() % static_cast<unsigned>(std::max(1, w * h - 2 * agents)));
        const MapfProblem p = test::randomTiny(rng, w, h, agents, obstacles / 2);
        compared += compareOnInstance(p, rng);
    }
    EXPECT_GT(compared, 600);
}

TEST(Sipp, SameCostsAsSpaceTimeAStarOnAWarehouse)
{
    std::mt19937_64 rng(7);
    const MapfProblem p = test::movingAiProblem("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 150);
    EXPECT_EQ(compareOnInstance(p, rng), 150);
}

TEST(Sipp, UnsolvableWhenTheGoalIsHeldOrTheWayIsShut)
{
    const MapfProblem p{OccupancyGrid(3, 1), {{0, 0}}, {{2, 0}}};
    const MapfInstance inst = makeInstance(p.grid, p.starts, p.goals);
    SafeIntervalTable table(inst.graph->cellCount());
    table.reserve({1});  // an agent parked in the middle cell for ever
    const SpaceTimeResult r = sipp(*inst.graph, {inst.starts[0], inst.goals[0], &inst.distanceToGoal[0], &table});
    EXPECT_FALSE(r.found);
    EXPECT_FALSE(r.stopped);
}

TEST(SafeIntervalTable, IntervalsAndRelease)
{
    SafeIntervalTable table(4);
    std::vector<SafeInterval> iv;
    table.reserve({0, 1, 1, 2});  // on 1 at t = 1, 2; arrives on 2 at t = 3
    table.intervals(1, iv);
    ASSERT_EQ(iv.size(), 2u);
    EXPECT_EQ(iv[0].lo, 0);
    EXPECT_EQ(iv[0].hi, 0);
    EXPECT_EQ(iv[1].lo, 3);
    EXPECT_EQ(iv[1].hi, SafeInterval::kForever);
    table.intervals(2, iv);
    ASSERT_EQ(iv.size(), 1u);
    EXPECT_EQ(iv[0].hi, 2);                      // held from t = 3 on
    EXPECT_TRUE(table.moveForbidden(1, 0, 0));   // swap of the move 0 -> 1 at t = 0
    EXPECT_TRUE(table.moveForbidden(2, 1, 2));   // swap of 1 -> 2 at t = 2
    EXPECT_FALSE(table.moveForbidden(1, 0, 1));  // a wait forbids no move
    const std::size_t before = table.size();
    table.reserve({3, 3, 1});  // a second path through cell 1 at t = 2
    table.release({3, 3, 1});
    EXPECT_EQ(table.size(), before);
    table.release({0, 1, 1, 2});
    EXPECT_EQ(table.size(), 0u);
    table.intervals(2, iv);
    ASSERT_EQ(iv.size(), 1u);
    EXPECT_EQ(iv[0].lo, 0);
    EXPECT_EQ(iv[0].hi, SafeInterval::kForever);
}

TEST(SafeIntervalTable, AWindowReservesOnlyItsSteps)
{
    SafeIntervalTable table(5, 2);
    std::vector<SafeInterval> iv;
    table.reserve({0, 1, 2, 3, 4});
    table.intervals(3, iv);  // reached at t = 3 > window: free
    ASSERT_EQ(iv.size(), 1u);
    EXPECT_EQ(iv[0].hi, SafeInterval::kForever);
    table.intervals(2, iv);
    ASSERT_EQ(iv.size(), 2u);
    EXPECT_EQ(iv[0].hi, 1);
    EXPECT_FALSE(table.moveForbidden(3, 2, 2));  // the move 2 -> 3 ends at t = 3, past the window
    EXPECT_TRUE(table.moveForbidden(2, 1, 1));
}

TEST(SafeIntervalTable, ClearedTableIsAFreshOne)
{
    // Random walks on a 6-cell path graph 0-1-2-3-4-5, reserved in rounds into one table cleared between rounds
    // and into a fresh table per round: every cell's intervals and every move's verdict must agree.
    std::mt19937 rng(7);
    SafeIntervalTable reused(6);
    for (int round = 0; round < 20; ++round)
    {
        SafeIntervalTable fresh(6);
        reused.clear();
        EXPECT_EQ(reused.size(), 0u);
        std::vector<int> goals{0, 1, 2, 3, 4, 5};
        std::shuffle(goals.begin(), goals.end(), rng);
        for (std::size_t p = 0; p < 3; ++p)  // three paths with distinct last cells (held goals)
        {
            CellPath path{static_cast<int>(rng() % 6)};
            for (int t = 0; t < 4; ++t)
                path.push_back(std::clamp(path.back() + static_cast<int>(rng() % 3) - 1, 0, 5));
            while (path.back() != goals[p])
                path.push_back(path.back() + (goals[p] > path.back() ? 1 : -1));
            reused.reserve(path);
            fresh.reserve(path);
        }
        EXPECT_EQ(reused.size(), fresh.size());
        for (int c = 0; c < 6; ++c)
        {
            std::vector<SafeInterval> a, b;
            reused.intervals(c, a);
            fresh.intervals(c, b);
            ASSERT_EQ(a.size(), b.size()) << "round " << round << " cell " << c;
            for (std::size_t k = 0; k < a.size(); ++k)
            {
                EXPECT_EQ(a[k].lo, b[k].lo);
                EXPECT_EQ(a[k].hi, b[k].hi);
            }
            for (int d = -1; d <= 1; d += 2)
            {
                if (c + d < 0 || c + d >= 6)
                    continue;
                for (int t = 0; t < 12; ++t)
                    EXPECT_EQ(reused.moveForbidden(c, c + d, t), fresh.moveForbidden(c, c + d, t));
            }
        }
    }
}
