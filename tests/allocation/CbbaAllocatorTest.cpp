// CBBA with time windows: conflict-free, feasible, convergent, never above the exact optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <tuple>

#include "allocation/CbbaAllocator.h"
#include "allocation/ExactAllocator.h"
#include "tests/allocation/TestInstances.h"

using namespace fleet;
using namespace fleet::allocation;

TEST(CbbaAllocator, ConflictFreeFeasibleAndBelowTheOptimum)
{
    std::mt19937_64 rng(51);
    int converged = 0;
    for (int k = 0; k < 300; ++k)
    {
        const int robots = std::uniform_int_distribution<int>(1, 3)(rng);
        const auto in = test::randomInstance(rng, robots, 7, test::Model::Deterministic);
        const AllocationProblem problem = test::toProblem(in);
        CbbaAllocator cbba;
        const auto r = cbba.allocate(problem);
        converged += r.note.empty() ? 1 : 0;
        std::vector<int> seen;
        for (std::size_t i = 0; i < r.assignments.size(); ++i)
        {
            double t = problem.robotStartTime(i);
            int at = -1;
            for (const auto &e : r.assignments[i].plan)
            {
                const std::size_t j = static_cast<std::size_t>(problem.taskIndex(e.task));
                const Task &task = problem.task(j);
                const double leg =
                    at < 0 ? problem.robotToTask(i, j) : problem.taskToTask(static_cast<std::size_t>(at), j);
                EXPECT_TRUE(e.onTime);
                EXPECT_EQ(e.start, std::max(task.release, t + leg));
                EXPECT_LE(e.finish, task.deadline);
                EXPECT_EQ(std::count(seen.begin(), seen.end(), e.task), 0);
                seen.push_back(e.task);
                t = e.finish;
                at = static_cast<int>(j);
            }
        }
        ExactAllocator exact;
        EXPECT_LE(r.expectedUtility, exact.allocate(problem).expectedUtility + 1e-9);
        CbbaAllocator again;
        EXPECT_EQ(again.allocate(problem).expectedUtility, r.expectedUtility);  // deterministic
    }
    EXPECT_EQ(converged, 300);
}

TEST(CbbaAllocator, EachRobotWinsTheTaskNearIt)
{
    // R1 at 0, R2 at 10; tasks at 1 and 9 with windows allowing either robot: the time-discounted bids make each
    // robot win the nearer task.
    AllocationProblem p({{1, {0, 0}, 0.0}, {2, {0, 0}, 0.0}},
                        {[]
                         {
                             Task t;
                             t.id = 1;
                             t.deadline = 100;
                             t.duration = 1;
                             t.utility = 1;
                             return t;
                         }(),
                         []
                         {
                             Task t;
                             t.id = 2;
                             t.deadline = 100;
                             t.duration = 1;
                             t.utility = 1;
                             return t;
                         }()},
                        {{1.0, 9.0}, {9.0, 1.0}}, {{0.0, 8.0}, {8.0, 0.0}});
    CbbaAllocator cbba;
    const auto r = cbba.allocate(p);
    ASSERT_EQ(r.assignments[0].plan.size(), 1u);
    ASSERT_EQ(r.assignments[1].plan.size(), 1u);
    EXPECT_EQ(r.assignments[0].plan[0].task, 1);
    EXPECT_EQ(r.assignments[1].plan[0].task, 2);
    EXPECT_NEAR(r.expectedUtility, 2.0, 1e-12);
}

namespace
{
    /** Robots and tasks on a line (robot r at 10 r, task j at 3 j), unit speed, windows no route misses. */
    AllocationProblem lineInstance(int robots, int tasks)
    {
        std::vector<RobotStart> rs;
        for (int r = 0; r < robots; ++r)
            rs.push_back({r, {10 * r, 0}, 0.0});
        std::vector<Task> ts;
        for (int j = 0; j < tasks; ++j)
        {
            Task t;
            t.id = j;
            t.deadline = 1e4;
            t.duration = 1;
            t.utility = 1 + j % 3;
            ts.push_back(t);
        }
        std::vector<std::vector<double>> rt(static_cast<std::size_t>(robots)), tt(static_cast<std::size_t>(tasks));
        for (int r = 0; r < robots; ++r)
            for (int j = 0; j < tasks; ++j)
                rt[static_cast<std::size_t>(r)].push_back(std::abs(10.0 * r - 3.0 * j));
        for (int a = 0; a < tasks; ++a)
            for (int b = 0; b < tasks; ++b)
                tt[static_cast<std::size_t>(a)].push_back(std::abs(3.0 * a - 3.0 * b));
        return AllocationProblem(rs, ts, rt, tt);
    }
}  // namespace

TEST(CbbaAllocator, ADeadlineBeforeTheFirstBidGivesEveryRobotOneTaskAtMost)
{
    // Unbounded, some robot's bundle holds several tasks; with its deadline already past, CBBA's first round
    // stops before its first task, and the greedy auction step after it gives every robot one task at most that
    // nobody else holds (every robot one here), the highest bids first.
    const AllocationProblem p = lineInstance(6, 20);
    CbbaAllocator unbounded;
    const auto full = unbounded.allocate(p);
    EXPECT_FALSE(full.clockStopped);
    std::size_t longest = 0;
    for (const auto &a : full.assignments)
        longest = std::max(longest, a.plan.size());
    EXPECT_GT(longest, 1u);

    CbbaAllocator late;
    late.setDeadline(std::chrono::steady_clock::now());
    const auto cut = late.allocate(p);
    EXPECT_TRUE(cut.clockStopped);
    std::vector<int> taken;
    for (const auto &a : cut.assignments)
    {
        ASSERT_EQ(a.plan.size(), 1u) << "robot " << a.robot;
        EXPECT_TRUE(a.plan[0].onTime);
        EXPECT_EQ(std::count(taken.begin(), taken.end(), a.plan[0].task), 0);
        taken.push_back(a.plan[0].task);
    }
    EXPECT_LE(cut.expectedUtility, full.expectedUtility + 1e-9);

    // The greedy auction by hand: robot r's bid for task j on an empty path is u_j exp(-f / T), f = |10 r - 3 j| + 1
    // its finish and T = 10^4 the horizon; the highest bids win, ties by robot, then task.
    std::vector<std::tuple<double, int, int>> bids;
    for (int r = 0; r < 6; ++r)
        for (int j = 0; j < 20; ++j)
            bids.emplace_back(-(1 + j % 3) * std::exp(-(std::abs(10.0 * r - 3.0 * j) + 1.0) / 1e4), r, j);
    std::sort(bids.begin(), bids.end());
    std::vector<int> expected(6, -1);
    std::vector<char> gone(20, 0);
    for (const auto &[bid, r, j] : bids)
        if (expected[static_cast<std::size_t>(r)] < 0 && !gone[static_cast<std::size_t>(j)])
        {
            expected[static_cast<std::size_t>(r)] = j;
            gone[static_cast<std::size_t>(j)] = 1;
        }
    for (std::size_t r = 0; r < 6; ++r)
        EXPECT_EQ(cut.assignments[r].plan[0].task, expected[r]) << "robot " << r;
}

TEST(CbbaAllocator, ACutAllocationIsTheGreedyAuctionStepOnRandomInstances)
{
    // With the deadline past, every bundle is empty after the cut, so a robot's bid for a task is the reward of
    // serving it first: p u exp(-(f - now) / T), f = max(release, ready + leg) + duration, T the horizon (latest
    // deadline - now, at least 1). The highest bids win, one task per robot, ties by robot, then task.
    std::mt19937_64 rng(77);
    int served = 0;
    for (int k = 0; k < 200; ++k)
    {
        const int robots = std::uniform_int_distribution<int>(1, 5)(rng);
        const int tasks = std::uniform_int_distribution<int>(1, 9)(rng);
        const AllocationProblem p =
            test::toProblem(test::randomInstance(rng, robots, tasks, test::Model::Deterministic));
        double horizon = 1.0;
        for (std::size_t j = 0; j < p.taskCount(); ++j)
            horizon = std::max(horizon, p.task(j).deadline - p.now());
        std::vector<std::tuple<double, std::size_t, std::size_t>> bids;
        for (std::size_t i = 0; i < p.robotCount(); ++i)
            for (std::size_t j = 0; j < p.taskCount(); ++j)
            {
                const Task &t = p.task(j);
                const double finish = std::max(t.release, p.robotStartTime(i) + p.robotToTask(i, j)) + t.duration;
                const double bid = p.success(i, j) * t.utility * std::exp(-(finish - p.now()) / horizon);
                if (finish <= t.deadline && bid > 0.0)
                    bids.emplace_back(-bid, i, j);
            }
        std::sort(bids.begin(), bids.end());
        std::vector<int> expected(p.robotCount(), -1);
        std::vector<char> gone(p.taskCount(), 0);
        for (const auto &[bid, i, j] : bids)
            if (expected[i] < 0 && !gone[j])
            {
                expected[i] = p.task(j).id;
                gone[j] = 1;
            }
        CbbaAllocator cbba;
        cbba.setDeadline(std::chrono::steady_clock::now());
        const auto r = cbba.allocate(p);
        ASSERT_TRUE(r.clockStopped);
        for (std::size_t i = 0; i < p.robotCount(); ++i)
        {
            ASSERT_LE(r.assignments[i].plan.size(), 1u) << "instance " << k << ", robot " << i;
            EXPECT_EQ(r.assignments[i].plan.empty() ? -1 : r.assignments[i].plan[0].task, expected[i])
                << "instance " << k << ", robot " << i;
            served += expected[i] >= 0 ? 1 : 0;
        }
    }
    EXPECT_GT(served, 300);  // the instances give most robots a task
}
