// SIPPS (planners/search/Sipps.h) against an independent oracle: dynamic programming over the time-expanded
// graph, with the other paths' claims computed here from the raw paths (not from the safe interval table), on
// random tiny instances with soft obstacles everywhere. Both must give the same fewest collisions and, among
// those, the same cost; the returned path is recounted by the oracle's own rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "planners/mapf/GridGraph.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipps.h"
#include "tests/planners/support/MapfInstances.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    /** The other agents' paths as the oracle reads them: a path claims its cell at each step before its last,
        and its last cell from then on, for ever; its moves x -> y at t forbid y -> x at t. */
    class Claims
    {
    public:
        explicit Claims(const std::vector<CellPath> &paths) : paths_(paths)
        {
        }
        bool occupied(int cell, int t) const
        {
            for (const CellPath &q : paths_)
            {
                const int last = static_cast<int>(q.size()) - 1;
                if ((t < last && q[static_cast<std::size_t>(t)] == cell) || (t >= last && q.back() == cell))
                    return true;
            }
            return false;
        }
        bool swaps(int from, int to, int t) const
        {
            for (const CellPath &q : paths_)
                if (t + 1 < static_cast<int>(q.size()) && q[static_cast<std::size_t>(t)] == to &&
                    q[static_cast<std::size_t>(t) + 1] == from)
                    return true;
            return false;
        }
        /** Collisions of moving (or waiting) from \e u at t to \e v at t + 1: entering a claimed run (a run goes on
            while the agent waits on a claimed cell) and a swap. */
        int step(int u, int v, int t) const
        {
            const int enter = occupied(v, t + 1) && !(u == v && occupied(u, t)) ? 1 : 0;
            return enter + (u != v && swaps(u, v, t) ? 1 : 0);
        }
        /** Collisions of staying on \e goal for ever from step \e t on (the runs entered after t). */
        int stayFrom(int goal, int t, int horizon) const
        {
            int c = 0;
            for (int s = t; s < horizon; ++s)
                c += step(goal, goal, s);
            return c;
        }
        /** Whether \e cell is claimed for ever by a path ending on it. */
        bool heldForever(int cell) const
        {
            for (const CellPath &q : paths_)
                if (q.back() == cell)
                    return true;
            return false;
        }
        int count(const CellPath &p, int horizon) const
        {
            int c = occupied(p.front(), 0) ? 1 : 0;
            for (std::size_t t = 0; t + 1 < p.size(); ++t)
                c += step(p[t], p[t + 1], static_cast<int>(t));
            return c + stayFrom(p.back(), static_cast<int>(p.size()) - 1, horizon);
        }

    private:
        const std::vector<CellPath> &paths_;
    };

    struct Best
    {
        bool found{false};
        int collisions{0};
        int cost{0};
    };

    /** The fewest collisions, then the lowest cost, over every path from \e start reaching \e goal by \e limit
        and staying there: collisions[v][t] by dynamic programming over steps. */
    Best oracle(const GridGraph &g, int start, int goal, const Claims &claims, int limit, int horizon)
    {
        constexpr int kInf = std::numeric_limits<int>::max() / 2;
        const auto cells = static_cast<std::size_t>(g.cellCount());
        std::vector<std::vector<int>> c(static_cast<std::size_t>(limit) + 1, std::vector<int>(cells, kInf));
        c[0][static_cast<std::size_t>(start)] = claims.occupied(start, 0) ? 1 : 0;
        for (int t = 0; t < limit; ++t)
            for (int u = 0; u < g.cellCount(); ++u)
            {
                const int here = c[static_cast<std::size_t>(t)][static_cast<std::size_t>(u)];
                if (here >= kInf)
                    continue;
                std::vector<int> next(g.neighbours(u), g.neighbours(u) + g.degree(u));
                next.push_back(u);
                for (int v : next)
                {
                    int &slot = c[static_cast<std::size_t>(t) + 1][static_cast<std::size_t>(v)];
                    slot = std::min(slot, here + claims.step(u, v, t));
                }
            }
        Best best;
        if (claims.heldForever(goal))
            return best;
        for (int t = 0; t <= limit; ++t)
        {
            const int here = c[static_cast<std::size_t>(t)][static_cast<std::size_t>(goal)];
            if (here >= kInf)
                continue;
            const int total = here + claims.stayFrom(goal, t, horizon);
            if (!best.found || total < best.collisions)
                best = {true, total, t};
        }
        return best;
    }

    bool walks(const GridGraph &g, const CellPath &p)
    {
        for (std::size_t t = 0; t + 1 < p.size(); ++t)
        {
            const int *nb = g.neighbours(p[t]);
            if (p[t] != p[t + 1] && std::find(nb, nb + g.degree(p[t]), p[t + 1]) == nb + g.degree(p[t]))
                return false;
        }
        return true;
    }
}  // namespace

TEST(Sipps, FewestCollisionsThenLowestCostAsTheTimeExpandedOracle)
{
    std::mt19937_64 rng(20261218);
    int compared = 0, withCollisions = 0, collisionFreeButLonger = 0;
    SippWorkspace workspace;
    for (int round = 0; round < 400; ++round)
    {
        const int w = 3 + static_cast<int>(rng() % 4), h = 2 + static_cast<int>(rng() % 3);
        const int obstacles = static_cast<int>(rng() % 3);
        const int agents = std::min(2 + static_cast<int>(rng() % 5), w * h - obstacles);
        const MapfProblem p = test::randomTiny(rng, w, h, agents, obstacles);
        const MapfInstance inst = makeInstance(p.grid, p.starts, p.goals);
        // Agents 1.. take random walks ending on their goals (they collide with each other and with agent 0).
        std::vector<CellPath> others;
        SafeIntervalTable table(inst.graph->cellCount());
        for (std::size_t a = 1; a < inst.agentCount(); ++a)
        {
            if (inst.distance(a, inst.starts[a]) < 0)
                continue;
            CellPath q{inst.starts[a]};
            const int steps = static_cast<int>(rng() % 8);
            for (int s = 0; s < steps || q.back() != inst.goals[a]; ++s)
            {
                const int u = q.back();
                const int *nb = inst.graph->neighbours(u);
                int v = u;
                if (s >= steps)  // head for the goal
                {
                    for (int k = 0; k < inst.graph->degree(u); ++k)
                        if (inst.distance(a, nb[k]) >= 0 && inst.distance(a, nb[k]) < inst.distance(a, v))
                            v = nb[k];
                }
                else if (rng() % 3 != 0 && inst.graph->degree(u) > 0)
                    v = nb[rng() % static_cast<unsigned>(inst.graph->degree(u))];
                q.push_back(v);
            }
            others.push_back(q);
            table.reserve(q);
        }
        if (inst.distance(0, inst.starts[0]) < 0)
            continue;
        const Claims claims(others);
        const int shortest = inst.distance(0, inst.starts[0]);
        const int limit = shortest + static_cast<int>(rng() % 6);
        int horizon = limit + 2;
        for (const CellPath &q : others)
            horizon = std::max(horizon, static_cast<int>(q.size()) + 2);
        const Best expected = oracle(*inst.graph, inst.starts[0], inst.goals[0], claims, limit, horizon);
        SippsQuery q{inst.starts[0], inst.goals[0], &inst.distanceToGoal[0], &table};
        q.costLimit = limit;
        q.workspace = (round % 2 == 0) ? &workspace : nullptr;
        const SpaceTimeResult r = sipps(*inst.graph, q);
        ASSERT_EQ(r.found, expected.found) << "round " << round;
        ++compared;
        if (!r.found)
            continue;
        const int cost = static_cast<int>(r.path.size()) - 1;
        EXPECT_EQ(r.conflicts, expected.collisions) << "round " << round;
        EXPECT_EQ(cost, expected.cost) << "round " << round;
        EXPECT_EQ(claims.count(r.path, horizon), r.conflicts) << "round " << round << ": the path's own count";
        EXPECT_EQ(r.path.front(), inst.starts[0]);
        EXPECT_EQ(r.path.back(), inst.goals[0]);
        EXPECT_TRUE(walks(*inst.graph, r.path)) << "round " << round;
        EXPECT_LE(cost, limit);
        withCollisions += r.conflicts > 0 ? 1 : 0;
        collisionFreeButLonger += (r.conflicts == 0 && cost > shortest) ? 1 : 0;
    }
    // The instances exercise both sides: answers that must collide, and detours that avoid every collision.
    EXPECT_GT(compared, 300);
    EXPECT_GT(withCollisions, 50);
    EXPECT_GT(collisionFreeButLonger, 10);
}

TEST(Sipps, PassesAParkedAgentItCannotAvoidAndFinishesOnAFreeGoal)
{
    // A corridor 0 - 1 - 2 with an agent parked on cell 1 for ever: hard SIPP finds no path; SIPPS goes through it
    // with one collision, and none on the goal.
    const MapfProblem p{OccupancyGrid(3, 1), {{0, 0}}, {{2, 0}}};
    const MapfInstance inst = makeInstance(p.grid, p.starts, p.goals);
    SafeIntervalTable table(inst.graph->cellCount());
    table.reserve({1});
    const SpaceTimeResult r = sipps(*inst.graph, {inst.starts[0], inst.goals[0], &inst.distanceToGoal[0], &table});
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.conflicts, 1);
    EXPECT_EQ(r.path, (CellPath{0, 1, 2}));
    // The goal held for ever by another path: no way to finish.
    SafeIntervalTable held(inst.graph->cellCount());
    held.reserve({1, 2});
    EXPECT_FALSE(sipps(*inst.graph, {inst.starts[0], inst.goals[0], &inst.distanceToGoal[0], &held}).found);
}
