// The problem type: validation, id order, metric detection, route evaluation, map travel times.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "allocation/AllocationProblem.h"
#include "allocation/RouteEvaluation.h"
#include "core/Error.h"
#include "core/TravelTimes.h"

using namespace fleet;
using namespace fleet::allocation;

namespace
{
    Task task(int id, double release = 0, double deadline = 10, double duration = 1, double utility = 1,
              double success = 1)
    {
        Task t;
        t.id = id;
        t.release = release;
        t.deadline = deadline;
        t.duration = duration;
        t.utility = utility;
        t.success = success;
        return t;
    }
    using Matrix = std::vector<std::vector<double>>;

    void expectInputError(const std::function<void()> &f, const std::string &fragment)
    {
        try
        {
            f();
            ADD_FAILURE() << "no InputError, expected one mentioning '" << fragment << "'";
        }
        catch (const InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(AllocationProblem, RejectsBadInstances)
{
    const std::vector<RobotStart> one{{1, {0, 0}, 0.0}};
    expectInputError(
        [&] {
            AllocationProblem({{1, {0, 0}, 0}, {1, {1, 1}, 0}}, {task(1)}, {{1}, {1}}, {{0}});
        },
        "duplicate robot id 1");
    expectInputError(
        [&] {
            AllocationProblem(one, {task(3), task(3)}, {{1, 1}}, Matrix(2, {0, 0}));
        },
        "duplicate task id 3");
    expectInputError([&] { AllocationProblem(one, {task(1, 0, 10, -1)}, {{1}}, {{0}}); }, "duration");
    expectInputError([&] { AllocationProblem(one, {task(1, 5, 4)}, {{1}}, {{0}}); }, "deadline before release");
    expectInputError([&] { AllocationProblem(one, {task(1, 0, 10, 1, 1, 1.5)}, {{1}}, {{0}}); }, "success");
    expectInputError([&] { AllocationProblem(one, {task(1)}, {{1, 2}}, {{0}}); }, "robot_to_task[0]");
    expectInputError([&] { AllocationProblem(one, {task(1)}, {{1}}, {{0}, {0}}); }, "task_to_task");
    expectInputError([&] { AllocationProblem(one, {task(1)}, {{-1}}, {{0}}); }, ">= 0");
    expectInputError([] { TravelModel::discrete({{0.5, 1.0}, {0.4, 2.0}}); }, "sum");
    expectInputError([] { TravelModel::discrete({{0.5, 1.0}, {0.5, -2.0}}); }, "scale");
}

TEST(AllocationProblem, SortsByIdAndDetectsTheTriangleInequality)
{
    AllocationProblem p({{5, {0, 0}, 2.0}, {2, {0, 0}, 0.0}}, {task(9), task(4)}, {{1, 2}, {3, 4}}, {{0, 5}, {5, 0}});
    EXPECT_EQ(p.robot(0).id, 2);
    EXPECT_EQ(p.task(0).id, 4);
    EXPECT_EQ(p.robotToTask(0, 0), 4.0);  // robot 2 to task 4
    EXPECT_EQ(p.robotToTask(1, 1), 1.0);  // robot 5 to task 9
    EXPECT_EQ(p.robotStartTime(1), 2.0);
    EXPECT_TRUE(p.metric());  // every direct leg is at most any two-leg detour
    AllocationProblem q({{1, {0, 0}, 0.0}}, {task(1), task(2)}, {{1, 2}}, {{0, 1}, {1, 0}});
    EXPECT_TRUE(q.metric());
    AllocationProblem r({{1, {0, 0}, 0.0}}, {task(1), task(2)}, {{1, 5}}, {{0, 1}, {1, 0}});
    EXPECT_FALSE(r.metric());  // 5 > 1 + 1
}

TEST(AllocationProblem, RouteValueEnumeratesTravelOutcomes)
{
    // One leg of 10 s, scale 0.5 or 1.5 with equal odds; the task must finish by 12 with Delta = 2.
    // Fast: arrive 5, done 7 (success .8 -> +.8 * 3). Slow: arrive 15, late. Then task 2 at distance 0 from task 1,
    // window [0, 30], Delta 1: always on time afterwards (+1). E = .5 * (2.4 + 1) + .5 * 1 = 2.2.
    AllocationProblem p({{1, {0, 0}, 0.0}}, {task(1, 0, 12, 2, 3, 0.8), task(2, 0, 30, 1, 1, 1.0)}, {{10, 10}},
                        {{0, 0}, {0, 0}}, TravelModel::discrete({{0.5, 0.5}, {0.5, 1.5}}));
    EXPECT_NEAR(expectedRouteUtility(p, 0, {0, 1}), 2.2, 1e-12);
    const auto plan = nominalSchedule(p, 0, {0, 1});  // nominal scale: 0.5 and 1.5 are equally near 1 -> 0.5
    EXPECT_EQ(plan[0].start, 5.0);
    EXPECT_EQ(plan[1].start, 7.0);
}

TEST(AllocationProblem, TravelTimesFromTheMap)
{
    OccupancyGrid grid(5, 3);
    grid.setBlocked(2, 0, true);
    grid.setBlocked(2, 1, true);  // a wall with a gap at the bottom row
    TravelTimes travel(grid, 2.0);
    Task a = task(1);
    a.cell = {4, 0};
    const auto p = AllocationProblem::fromTravelTimes({{1, {0, 0}, 0.0}}, {a}, travel);
    EXPECT_DOUBLE_EQ(p.robotToTask(0, 0), 8.0 / 2.0);  // down 2, across 4, up 2
    EXPECT_TRUE(p.metric());
}

TEST(AllocationProblem, MapTravelTimesPassTheTriangleCheckTheyAreSpared)
{
    // fromTravelTimes skips the cubic triangle-inequality check: shortest-path steps at one speed obey it by
    // construction. The checked constructor, given the same matrices, must agree, on maps with walls and at a
    // speed whose divisions round.
    std::mt19937_64 rng(99);
    for (int trial = 0; trial < 20; ++trial)
    {
        OccupancyGrid grid(9, 7);
        std::vector<Cell> free;
        for (int y = 0; y < 7; ++y)
            for (int x = 0; x < 9; ++x)
            {
                grid.setBlocked(x, y, std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.25);
                if (!grid.blocked(x, y))
                    free.push_back({x, y});
            }
        if (free.size() < 12)
            continue;
        std::shuffle(free.begin(), free.end(), rng);
        TravelTimes travel(grid, 1.3);
        std::vector<RobotStart> robots;
        std::vector<Task> tasks;
        for (int i = 0; i < 4; ++i)
            robots.push_back({i, free[static_cast<std::size_t>(i)], 0.0});
        for (int j = 0; j < 8; ++j)
        {
            Task t = task(j);
            t.cell = free[static_cast<std::size_t>(4 + j)];
            tasks.push_back(t);
        }
        const auto p = AllocationProblem::fromTravelTimes(robots, tasks, travel);
        Matrix rt(robots.size(), std::vector<double>(tasks.size())),
            tt(tasks.size(), std::vector<double>(tasks.size()));
        for (std::size_t j = 0; j < tasks.size(); ++j)
        {
            for (std::size_t i = 0; i < robots.size(); ++i)
                rt[i][j] = p.robotToTask(i, j);
            for (std::size_t a = 0; a < tasks.size(); ++a)
                tt[a][j] = p.taskToTask(a, j);
        }
        const AllocationProblem checked(robots, tasks, rt, tt);
        EXPECT_TRUE(p.metric()) << trial;
        EXPECT_TRUE(checked.metric()) << trial;
        for (std::size_t j = 0; j < tasks.size(); ++j)
            EXPECT_EQ(p.fastestInto(j), checked.fastestInto(j)) << trial;
    }
}
