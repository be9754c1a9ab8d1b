// The action dependency graph keeps a plan's order of entry into every cell and never lets two robots share a
// cell, whatever the delays: random valid plans (prioritized space-time search without following, built here)
// and random invalid ones (independent shortest paths) are executed in a discrete-event simulation with
// random move durations of 1 to 11 times the nominal one, and the executed log is checked by
// support/ExecutedOrderChecker.h, which shares no code with the graph.
#include <gtest/gtest.h>

#include <deque>
#include <queue>
#include <random>

#include "allocation/execution/ActionDependencyGraph.h"
#include "tests/policies/support/ExecutedOrderChecker.h"

namespace
{
    using fleet::Cell;
    using fleet::execution::ActionDependencyGraph;
    using fleet::testing::CellPlan;
    using fleet::testing::checkExecution;
    using fleet::testing::MoveEvent;

    constexpr int kHorizon = 80;

    struct Instance
    {
        fleet::OccupancyGrid grid;
        std::vector<Cell> starts, goals;
    };

    Instance randomInstance(std::mt19937_64 &rng, int robots)
    {
        Instance in{fleet::OccupancyGrid(8, 8), {}, {}};
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                in.grid.setBlocked(x, y, u(rng) < 0.15);
        std::vector<Cell> free;
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                if (!in.grid.blocked(x, y))
                    free.push_back({x, y});
        std::shuffle(free.begin(), free.end(), rng);
        for (int r = 0; r < robots; ++r)
        {
            in.starts.push_back(free[static_cast<std::size_t>(r)]);
            in.goals.push_back(free[static_cast<std::size_t>(robots + r)]);
        }
        return in;
    }

    std::vector<Cell> moves(const fleet::OccupancyGrid &g, const Cell &c)
    {
        std::vector<Cell> out{c};
        const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k)
        {
            const Cell n{c.x + dx[k], c.y + dy[k]};
            if (g.inBounds(n.x, n.y) && !g.blocked(n.x, n.y))
                out.push_back(n);
        }
        return out;
    }

    /** Drops waits: the cells a robot visits and the step it reaches each. */
    void compress(const std::vector<Cell> &timed, std::vector<Cell> &cells, std::vector<double> &steps)
    {
        cells.assign(1, timed[0]);
        steps.assign(1, 0.0);
        for (std::size_t t = 1; t < timed.size(); ++t)
            if (timed[t] != cells.back())
            {
                cells.push_back(timed[t]);
                steps.push_back(static_cast<double>(t));
            }
    }

    /** Prioritized planning by breadth-first space-time search: no robot enters a cell another robot is in at the
        step before or the step after (no vertex conflict, no swap, no following), and robots stay on their goals.
        False when some robot finds no path within the horizon. */
    bool prioritizedPlan(const Instance &in, CellPlan &plan)
    {
        const int cells = in.grid.cellCount();
        std::vector<std::vector<int>> owner(kHorizon + 2, std::vector<int>(static_cast<std::size_t>(cells), -1));
        const std::size_t n = in.starts.size();
        plan.cells.assign(n, {});
        plan.steps.assign(n, {});
        for (std::size_t r = 0; r < n; ++r)
        {
            const auto freeFor = [&](const Cell &c, int t)
            {
                const int o = owner[static_cast<std::size_t>(t)][static_cast<std::size_t>(in.grid.index(c))];
                return o < 0 || o == static_cast<int>(r);
            };
            // parent[t][cell]: the cell at t - 1 (index + 1; 0 = unvisited).
            std::vector<std::vector<int>> parent(kHorizon + 1, std::vector<int>(static_cast<std::size_t>(cells), 0));
            std::deque<std::pair<Cell, int>> queue{{in.starts[r], 0}};
            parent[0][static_cast<std::size_t>(in.grid.index(in.starts[r]))] = -1;
            int arrival = -1;
            while (!queue.empty() && arrival < 0)
            {
                const auto [c, t] = queue.front();
                queue.pop_front();
                bool stays = c == in.goals[r];
                for (int u = t; stays && u <= kHorizon + 1; ++u)
                    stays = freeFor(c, u);
                if (stays)
                {
                    arrival = t;
                    break;
                }
                if (t == kHorizon)
                    continue;
                for (const Cell &next : moves(in.grid, c))
                {
                    auto &p = parent[static_cast<std::size_t>(t + 1)][static_cast<std::size_t>(in.grid.index(next))];
                    const bool ok = freeFor(next, t + 1) && freeFor(next, t) && freeFor(next, t + 2) &&
                                    (next == c || freeFor(c, t + 1));
                    if (p == 0 && ok)
                    {
                        p = in.grid.index(c) + 1;
                        queue.push_back({next, t + 1});
                    }
                }
            }
            if (arrival < 0)
                return false;
            std::vector<Cell> timed(static_cast<std::size_t>(arrival) + 1);
            Cell c = in.goals[r];
            for (int t = arrival; t >= 0; --t)
            {
                timed[static_cast<std::size_t>(t)] = c;
                const int p = parent[static_cast<std::size_t>(t)][static_cast<std::size_t>(in.grid.index(c))];
                if (p > 0)
                    c = in.grid.cellAt(p - 1);
            }
            for (int t = 0; t <= kHorizon + 1; ++t)
            {
                const Cell at = timed[static_cast<std::size_t>(std::min(t, arrival))];
                owner[static_cast<std::size_t>(t)][static_cast<std::size_t>(in.grid.index(at))] = static_cast<int>(r);
            }
            compress(timed, plan.cells[r], plan.steps[r]);
        }
        return true;
    }

    /** Every robot on its own shortest path, one cell per step, others ignored (conflicts included). */
    CellPlan independentPlan(const Instance &in)
    {
        CellPlan plan;
        for (std::size_t r = 0; r < in.starts.size(); ++r)
        {
            std::vector<int> parent(static_cast<std::size_t>(in.grid.cellCount()), -2);
            std::deque<Cell> queue{in.starts[r]};
            parent[static_cast<std::size_t>(in.grid.index(in.starts[r]))] = -1;
            while (!queue.empty())
            {
                const Cell c = queue.front();
                queue.pop_front();
                for (const Cell &next : moves(in.grid, c))
                    if (parent[static_cast<std::size_t>(in.grid.index(next))] == -2)
                    {
                        parent[static_cast<std::size_t>(in.grid.index(next))] = in.grid.index(c);
                        queue.push_back(next);
                    }
            }
            std::vector<Cell> path;
            if (parent[static_cast<std::size_t>(in.grid.index(in.goals[r]))] != -2)
                for (int c = in.grid.index(in.goals[r]); c >= 0; c = parent[static_cast<std::size_t>(c)])
                    path.insert(path.begin(), in.grid.cellAt(c));
            else
                path = {in.starts[r]};
            std::vector<Cell> cells;
            std::vector<double> steps;
            compress(path, cells, steps);
            plan.cells.push_back(cells);
            plan.steps.push_back(steps);
        }
        return plan;
    }

    /** The plan's planned steps as the graph takes them (whole steps). */
    std::vector<std::vector<int>> wholeSteps(const CellPlan &plan)
    {
        std::vector<std::vector<int>> out;
        for (const auto &robot : plan.steps)
            out.emplace_back(robot.begin(), robot.end());
        return out;
    }

    /** Discrete-event execution through the graph: a robot starts its next move as soon as the graph lets it;
        each move lasts 1 + U(0, 10) time units. Returns the log; \e finished: every move completed. */
    std::vector<MoveEvent> execute(const CellPlan &plan, std::mt19937_64 &rng, bool &finished)
    {
        ActionDependencyGraph graph;
        graph.build(plan.cells, wholeSteps(plan));
        std::uniform_real_distribution<double> delay(0.0, 10.0);
        using Due = std::tuple<double, int, std::size_t>;  // end time, robot, log entry
        std::priority_queue<Due, std::vector<Due>, std::greater<Due>> due;
        std::vector<MoveEvent> log;
        double now = 0.0;
        for (;;)
        {
            for (std::size_t r = 0; r < plan.cells.size(); ++r)
            {
                const int ri = static_cast<int>(r);
                const std::size_t m = graph.started(ri);
                if (m < graph.moveCount(ri) && graph.ready(ri, m))
                {
                    EXPECT_TRUE(graph.tryStart(ri, m));
                    const double end = now + 1.0 + delay(rng);
                    log.push_back({now, end, ri, plan.cells[r][m], plan.cells[r][m + 1]});
                    due.emplace(end, ri, log.size() - 1);
                }
            }
            if (due.empty())
                break;
            const auto [end, r, entry] = due.top();
            due.pop();
            now = end;
            graph.complete(r, graph.started(r) - 1);
            (void)entry;
        }
        finished = true;
        for (std::size_t r = 0; r < plan.cells.size(); ++r)
            finished = finished && graph.completed(static_cast<int>(r)) == graph.moveCount(static_cast<int>(r));
        return log;
    }
}  // namespace

TEST(ActionDependencyGraph, DelayedRobotKeepsItsTurnAtTheCrossing)
{
    // Robot 0 crosses (1, 1) at step 1, robot 1 at step 2 (it waits one step at (1, 2)).
    ActionDependencyGraph g;
    g.build({{{0, 1}, {1, 1}, {2, 1}}, {{1, 2}, {1, 1}, {1, 0}}}, {{0, 1, 2}, {0, 2, 3}});
    ASSERT_TRUE(g.acyclic());
    ASSERT_EQ(g.crossDependencies(1, 0).size(), 1u);
    EXPECT_EQ(g.crossDependencies(1, 0)[0], ActionDependencyGraph::MoveId(0, 1));
    EXPECT_FALSE(g.ready(1, 0));  // robot 0 has not even started: robot 1 waits however long that takes
    EXPECT_TRUE(g.tryStart(0, 0));
    g.complete(0, 0);
    EXPECT_FALSE(g.ready(1, 0));  // robot 0 is in the crossing
    EXPECT_TRUE(g.tryStart(0, 1));
    EXPECT_FALSE(g.ready(1, 0));  // robot 0 is leaving it
    g.complete(0, 1);
    EXPECT_TRUE(g.tryStart(1, 0));
}

TEST(ActionDependencyGraph, RobotThatStaysHoldsItsCellUntilTheNextPlan)
{
    ActionDependencyGraph g;
    g.build({{{0, 0}, {1, 0}}, {{2, 0}, {1, 0}}}, {{0, 1}, {0, 5}});
    ASSERT_EQ(g.crossDependencies(1, 0).size(), 1u);
    EXPECT_EQ(g.crossDependencies(1, 0)[0], ActionDependencyGraph::MoveId(0, 1));  // the never-completing move
    EXPECT_TRUE(g.tryStart(0, 0));
    g.complete(0, 0);
    EXPECT_FALSE(g.ready(1, 0));
    EXPECT_TRUE(g.acyclic());
}

TEST(ActionDependencyGraph, SwapIsACycle)
{
    ActionDependencyGraph g;
    g.build({{{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}}, {{0, 1}, {0, 1}});
    EXPECT_FALSE(g.acyclic());
    EXPECT_FALSE(g.ready(0, 0));
    EXPECT_FALSE(g.ready(1, 0));
}

TEST(ActionDependencyGraph, StartedMoveDependsOnNothing)
{
    // Robot 0 was between (0, 0) and (1, 0) at the replan; robot 1 is planned into (0, 0) right away.
    ActionDependencyGraph g;
    g.build({{{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {0, 0}}}, {{-1, 0, 1}, {0, 1}}, {1, 0});
    EXPECT_EQ(g.started(0), 1u);
    EXPECT_TRUE(g.inFlight(0));
    EXPECT_EQ(g.committedCell(0), (Cell{1, 0}));
    EXPECT_FALSE(g.ready(1, 0));  // (0, 0) is still held by robot 0's move under way
    g.complete(0, 0);
    EXPECT_TRUE(g.ready(1, 0));
}

TEST(ActionDependencyGraph, RandomDelaysKeepValidPlansOrderedAndApart)
{
    std::mt19937_64 rng(20190401);
    int checked = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        const Instance in = randomInstance(rng, 2 + trial % 7);
        CellPlan plan;
        if (!prioritizedPlan(in, plan))
            continue;
        ActionDependencyGraph g;
        g.build(plan.cells, wholeSteps(plan));
        ASSERT_TRUE(g.acyclic()) << "trial " << trial;
        for (int run = 0; run < 5; ++run)
        {
            bool finished = false;
            const auto log = execute(plan, rng, finished);
            EXPECT_TRUE(finished) << "trial " << trial << " run " << run;  // an acyclic graph never deadlocks
            EXPECT_EQ(checkExecution(plan, log, true), "") << "trial " << trial << " run " << run;
        }
        ++checked;
    }
    EXPECT_GE(checked, 200);
}

TEST(ActionDependencyGraph, RandomDelaysKeepConflictingPlansApart)
{
    // Independent shortest paths meet and swap: execution may stop (a cycle), but never puts two robots in one cell.
    std::mt19937_64 rng(7);
    int stopped = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        const CellPlan plan = independentPlan(randomInstance(rng, 2 + trial % 7));
        bool finished = false;
        const auto log = execute(plan, rng, finished);
        EXPECT_EQ(checkExecution(plan, log, finished), "") << "trial " << trial;
        stopped += !finished;
    }
    EXPECT_GT(stopped, 0);  // the instances do include conflicts the graph had to hold
}

TEST(ExecutedOrderChecker, RejectsWrongOrderSharedCellAndSwap)
{
    const CellPlan cross{{{{0, 1}, {1, 1}, {2, 1}}, {{1, 2}, {1, 1}, {1, 0}}}, {{0, 1, 2}, {0, 2, 3}}};
    const std::vector<MoveEvent> inOrder{
        {0, 1, 0, {0, 1}, {1, 1}}, {1, 2, 0, {1, 1}, {2, 1}}, {2, 3, 1, {1, 2}, {1, 1}}, {3, 4, 1, {1, 1}, {1, 0}}};
    EXPECT_EQ(checkExecution(cross, inOrder, true), "");
    const std::vector<MoveEvent> robot1First{
        {0, 1, 1, {1, 2}, {1, 1}}, {1, 2, 1, {1, 1}, {1, 0}}, {2, 3, 0, {0, 1}, {1, 1}}, {3, 4, 0, {1, 1}, {2, 1}}};
    EXPECT_NE(checkExecution(cross, robot1First, true).find("planned robot"), std::string::npos);
    const std::vector<MoveEvent> together{{0, 1, 0, {0, 1}, {1, 1}}, {0.5, 1.5, 1, {1, 2}, {1, 1}}};
    EXPECT_NE(checkExecution(cross, together, false), "");
    const CellPlan swap{{{{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}}, {{0, 1}, {0, 2}}};
    const std::vector<MoveEvent> swapped{{0, 1, 0, {0, 0}, {1, 0}}, {0, 1, 1, {1, 0}, {0, 0}}};
    EXPECT_NE(checkExecution(swap, swapped, true).find("held by"), std::string::npos);
}
