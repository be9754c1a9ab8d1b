// The planner test battery, in the spirit of OMPL's tests/base/PlannerTest.h: every planner in the registry
// (built-in, registered later, or a plugin named in FLEET_BATTERY_PLUGINS) gets the same checks by being
// registered. Joint planners: valid plans on fixed small instances and on a MovingAI instance (independent
// validator, cost against brute force or the sum of BFS distances), statuses on unsolvable instances (complete
// planners must prove them unsolvable, incomplete ones must not claim a plan) and on malformed ones, a tiny time
// limit on a hard instance, determinism, and clear() then solve() again. Single-agent planners (GridStateSpace,
// SpaceTimeStateSpace) get the single-agent variant of the same checks.
#include <gtest/gtest.h>

#include <iostream>

#include "core/io/MapIO.h"
#include "core/io/MovingAiScenario.h"
#include "tests/planners/support/PlanValidator.h"
#include "tests/planners/support/PlannerBattery.h"
#include "tests/support/TestData.h"

using namespace fleet;
using namespace fleet::planners;
using fleet::test::BatteryRun;
using fleet::test::PlannerUnderTest;
namespace ob = ompl::base;

namespace
{
    /** Generous: planners must return long before it on everything but the hard instance. */
    constexpr double kTimeLimit = 30.0;
    /** For the tiny instances: complete planners answer them at once; an incomplete one may run out of time. */
    constexpr double kTinyTimeLimit = 5.0;

    struct NamedProblem
    {
        std::string name;
        MapfProblem problem;
    };

    OccupancyGrid fromRows(const std::vector<std::string> &rows)
    {
        OccupancyGrid g(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x)
                g.setBlocked(x, y, rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '@');
        return g;
    }

    MapfProblem movingAi(const std::string &map, const std::string &scen, std::size_t k)
    {
        const OccupancyGrid grid = readMovingAiMap(test::movingAiPath("maps/" + map + ".map"));
        MapfProblem p{grid, {}, {}};
        for (const auto &a :
             scenarioInstance(readMovingAiScenario(test::movingAiPath("scen/" + scen + ".scen")), k, grid, scen))
        {
            p.starts.push_back(a.start);
            p.goals.push_back(a.goal);
        }
        return p;
    }

    long sumOfBfsDistances(const MapfProblem &p)
    {
        long sum = 0;
        for (std::size_t i = 0; i < p.starts.size(); ++i)
            sum += test::bfsDistance(p.grid, p.starts[i], p.goals[i]);
        return sum;
    }

    /** The brute-force optimum on instances small enough for it (at most 16 cells), else the sum of BFS
        distances. */
    long lowerBound(const MapfProblem &p)
    {
        if (p.grid.width() * p.grid.height() > 16)
            return sumOfBfsDistances(p);
        const auto optimum = test::bruteForceSoc(p.grid, p.starts, p.goals);
        EXPECT_TRUE(optimum.has_value()) << "a solvable tiny instance";
        return optimum.value_or(0);
    }

    /** Tiny instances every planner must solve: the agents' shortest paths never meet. */
    std::vector<NamedProblem> independentInstances()
    {
        return {{"one agent", {OccupancyGrid(5, 3), {{0, 0}}, {{4, 2}}}},
                {"parallel rows",
                 {OccupancyGrid(8, 8), {{0, 0}, {0, 3}, {0, 6}, {7, 7}}, {{7, 0}, {7, 3}, {7, 6}, {0, 7}}}},
                {"agent already on its goal", {OccupancyGrid(4, 4), {{0, 0}, {3, 3}}, {{3, 0}, {3, 3}}}}};
    }

    /** Tiny solvable instances where agents interact; a complete planner must solve them. */
    std::vector<NamedProblem> interactingInstances()
    {
        return {{"following", {OccupancyGrid(4, 1), {{1, 0}, {0, 0}}, {{3, 0}, {2, 0}}}},
                {"rotation", {OccupancyGrid(2, 2), {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{1, 0}, {1, 1}, {0, 1}, {0, 0}}}},
                {"leaving the goal", {fromRows({"...", "@.@"}), {{1, 0}, {0, 0}}, {{1, 0}, {2, 0}}}},
                {"swap through a bay", {fromRows({".....", "@@.@@"}), {{0, 0}, {4, 0}}, {{4, 0}, {0, 0}}}},
                {"crossing", {OccupancyGrid(3, 3), {{0, 1}, {1, 0}}, {{2, 1}, {1, 2}}}}};
    }

    /** Instances with no plan at all (the brute-force oracle confirms it). */
    std::vector<NamedProblem> unsolvableInstances()
    {
        MapfProblem walled{OccupancyGrid(4, 4), {{0, 0}, {3, 0}}, {{0, 3}, {3, 3}}};
        for (int x = 0; x < 4; ++x)
            walled.grid.setBlocked(x, 2, true);
        return {{"swap in a two-cell corridor", {OccupancyGrid(2, 1), {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}}},
                {"swap in a corridor without a bay", {OccupancyGrid(6, 1), {{0, 0}, {5, 0}}, {{5, 0}, {0, 0}}}},
                {"goals behind a wall", walled}};
    }

    /** Instances that are not MAPF instances at all. */
    std::vector<NamedProblem> malformedInstances()
    {
        MapfProblem startBlocked{OccupancyGrid(4, 4), {{1, 1}, {0, 0}}, {{3, 3}, {3, 0}}};
        startBlocked.grid.setBlocked(1, 1, true);
        MapfProblem goalBlocked{OccupancyGrid(4, 4), {{0, 0}, {0, 3}}, {{2, 2}, {3, 0}}};
        goalBlocked.grid.setBlocked(2, 2, true);
        return {{"start in an obstacle", startBlocked},
                {"goal in an obstacle", goalBlocked},
                {"duplicate starts", {OccupancyGrid(4, 4), {{0, 0}, {0, 0}}, {{3, 3}, {3, 0}}}},
                {"duplicate goals", {OccupancyGrid(4, 4), {{0, 0}, {3, 0}}, {{2, 2}, {2, 2}}}}};
    }

    /** Runs the validator on a solution; returns its sum of costs (or -1 after a failure). */
    long expectValidPlan(const std::string &what, const MapfProblem &p, const BatteryRun &run)
    {
        EXPECT_TRUE(run.hasSolution) << what << ": EXACT_SOLUTION without a solution path";
        const test::Verdict v = test::validatePlan(p.grid, p.starts, p.goals, run.paths);
        EXPECT_TRUE(v.valid) << what << ": " << v.error;
        return v.valid ? v.soc : -1;
    }

    std::string describe(const BatteryRun &run)
    {
        if (run.inputError)
            return "InputError: " + run.error;
        switch (ob::PlannerStatus::StatusType(run.status))
        {
            case ob::PlannerStatus::EXACT_SOLUTION:
                return "EXACT_SOLUTION";
            case ob::PlannerStatus::APPROXIMATE_SOLUTION:
                return "APPROXIMATE_SOLUTION";
            case ob::PlannerStatus::TIMEOUT:
                return "TIMEOUT";
            case ob::PlannerStatus::ABORT:
                return "ABORT";
            case ob::PlannerStatus::INVALID_START:
                return "INVALID_START";
            case ob::PlannerStatus::INVALID_GOAL:
                return "INVALID_GOAL";
            case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
                return "UNRECOGNIZED_GOAL_TYPE";
            case ob::PlannerStatus::CRASH:
                return "CRASH";
            default:
                break;
        }
        return "status " + std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(run.status)));
    }

    /** Both runs must have ended by themselves (a run cut by the clock depends on the machine's speed). */
    void expectSameRun(const BatteryRun &a, const BatteryRun &b, const std::string &what)
    {
        ASSERT_NE(ob::PlannerStatus::StatusType(a.status), ob::PlannerStatus::TIMEOUT) << what;
        ASSERT_NE(ob::PlannerStatus::StatusType(b.status), ob::PlannerStatus::TIMEOUT) << what;
        EXPECT_EQ(ob::PlannerStatus::StatusType(a.status), ob::PlannerStatus::StatusType(b.status)) << what;
        EXPECT_EQ(a.paths, b.paths) << what;
        EXPECT_EQ(a.highLevelExpanded, b.highLevelExpanded) << what;
        EXPECT_EQ(a.lowLevelExpanded, b.lowLevelExpanded) << what;
    }

    /** Checks shared by both variants: a planner that does not solve \e p must say why, and hold no path. */
    void expectNoSolutionClaimed(const std::string &what, const BatteryRun &run)
    {
        EXPECT_FALSE(run.exact()) << what;
        EXPECT_NE(ob::PlannerStatus::StatusType(run.status), ob::PlannerStatus::APPROXIMATE_SOLUTION) << what;
        EXPECT_FALSE(run.hasSolution) << what << ": a solution path was added";
    }

    bool provedUnsolvable(const BatteryRun &run)
    {
        switch (ob::PlannerStatus::StatusType(run.status))
        {
            case ob::PlannerStatus::ABORT:
            case ob::PlannerStatus::INVALID_START:
            case ob::PlannerStatus::INVALID_GOAL:
                return !run.inputError;
            default:
                return false;
        }
    }

    void expectRejectedAsMalformed(const std::string &what, const BatteryRun &run)
    {
        const auto s = ob::PlannerStatus::StatusType(run.status);
        EXPECT_TRUE(run.inputError || s == ob::PlannerStatus::INVALID_START || s == ob::PlannerStatus::INVALID_GOAL)
            << what << ": " << describe(run);
        EXPECT_FALSE(run.hasSolution) << what;
    }

    /** A time limit of 10 ms (and one already expired) must be honoured: the planner returns within a generous
        bound past it; if it does claim a plan, the plan is valid. */
    void expectTimeLimitHonoured(const std::string &planner, const MapfProblem &hard)
    {
        for (const double limit : {0.01, 0.0})
        {
            const BatteryRun run = test::runOnce(planner, hard, limit);
            EXPECT_LT(run.seconds, limit + 5.0) << "time limit " << limit << " s: " << describe(run);
            if (run.exact())
                expectValidPlan("time limit " + std::to_string(limit), hard, run);
            else
                expectNoSolutionClaimed("time limit " + std::to_string(limit), run);
        }
    }

    class JointPlannerBattery : public ::testing::TestWithParam<std::string>
    {
    };

    class SingleAgentPlannerBattery : public ::testing::TestWithParam<std::string>
    {
    };

    std::string paramName(const ::testing::TestParamInfo<std::string> &info)
    {
        return test::testNameFor(info.param);
    }
}  // namespace

TEST_P(JointPlannerBattery, ValidPlansOnFixedInstances)
{
    const std::string planner = GetParam();
    const bool complete = PlannerRegistry::instance().info(planner).complete;
    auto check = [&](const NamedProblem &c, bool mustSolve)
    {
        SCOPED_TRACE(c.name);
        const BatteryRun run = test::runOnce(planner, c.problem, kTinyTimeLimit);
        if (mustSolve)
        {
            ASSERT_TRUE(run.exact()) << describe(run);
        }
        if (!run.exact())
        {
            std::cout << planner << " (incomplete) did not solve \"" << c.name << "\": " << describe(run) << "\n";
            expectNoSolutionClaimed(c.name, run);
            return;
        }
        const long soc = expectValidPlan(c.name, c.problem, run);
        EXPECT_GE(soc, lowerBound(c.problem)) << "a valid plan cannot cost less than the optimum";
    };
    for (const auto &c : independentInstances())
        check(c, true);
    for (const auto &c : interactingInstances())
        check(c, complete);
}

TEST_P(JointPlannerBattery, ValidPlanOnAMovingAiInstance)
{
    const std::string planner = GetParam();
    const bool complete = PlannerRegistry::instance().info(planner).complete;
    const MapfProblem p = movingAi("random-32-32-20", "random-32-32-20-random-1", 10);
    const BatteryRun run = test::runOnce(planner, p, kTimeLimit);
    if (complete)
    {
        ASSERT_TRUE(run.exact()) << describe(run);
    }
    if (!run.exact())
    {
        expectNoSolutionClaimed("random-32-32-20", run);
        return;
    }
    EXPECT_GE(expectValidPlan("random-32-32-20", p, run), sumOfBfsDistances(p));
}

TEST_P(JointPlannerBattery, StatusesOnUnsolvableInstances)
{
    const std::string planner = GetParam();
    const bool complete = PlannerRegistry::instance().info(planner).complete;
    for (const auto &c : unsolvableInstances())
    {
        SCOPED_TRACE(c.name);
        ASSERT_FALSE(test::bruteForceSoc(c.problem.grid, c.problem.starts, c.problem.goals).has_value());
        const BatteryRun run = test::runOnce(planner, c.problem, kTinyTimeLimit);
        expectNoSolutionClaimed(c.name, run);
        if (complete)
        {
            EXPECT_TRUE(provedUnsolvable(run)) << "a complete planner must report it unsolvable: " << describe(run);
        }
    }
}

TEST_P(JointPlannerBattery, RejectsMalformedInstances)
{
    for (const auto &c : malformedInstances())
    {
        SCOPED_TRACE(c.name);
        expectRejectedAsMalformed(c.name, test::runOnce(GetParam(), c.problem, kTinyTimeLimit));
    }
}

TEST_P(JointPlannerBattery, HonoursATinyTimeLimit)
{
    expectTimeLimitHonoured(GetParam(), movingAi("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-even-10", 60));
}

TEST_P(JointPlannerBattery, AnExpiredConditionYieldsTimeout)
{
    // A termination condition that is already true when solve() begins: every set-up step polls it, so the answer
    // is TIMEOUT with no solution, on a tiny instance as on a large one.
    const std::vector<NamedProblem> cases = {
        {"one agent", independentInstances().front().problem},
        {"warehouse-10-20-10-2-1, 200 agents",
         movingAi("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 200)}};
    for (const auto &c : cases)
    {
        SCOPED_TRACE(c.name);
        const BatteryRun run = test::runOnce(GetParam(), c.problem, 0.0);
        EXPECT_EQ(ob::PlannerStatus::StatusType(run.status), ob::PlannerStatus::TIMEOUT) << describe(run);
        expectNoSolutionClaimed(c.name, run);
    }
}

TEST_P(JointPlannerBattery, Deterministic)
{
    const MapfProblem p = movingAi("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 20);
    const BatteryRun a = test::runOnce(GetParam(), p, kTimeLimit);
    const BatteryRun b = test::runOnce(GetParam(), p, kTimeLimit);
    expectSameRun(a, b, "two fresh planners");
}

TEST_P(JointPlannerBattery, ClearThenSolveAgain)
{
    const MapfProblem p = movingAi("room-32-32-4", "room-32-32-4-random-1", 8);
    PlannerUnderTest planner(GetParam(), p);
    const BatteryRun first = planner.solve(kTimeLimit);
    planner.clear();
    const BatteryRun second = planner.solve(kTimeLimit);
    expectSameRun(first, second, "after clear()");
    if (first.exact())
        expectValidPlan("room-32-32-4", p, first);
}

INSTANTIATE_TEST_SUITE_P(Registry, JointPlannerBattery, ::testing::ValuesIn(test::batteryPlannerNames(true)),
                         paramName);

namespace
{
    MapfProblem single(OccupancyGrid grid, Cell start, Cell goal)
    {
        return {std::move(grid), {start}, {goal}};
    }
}  // namespace

TEST_P(SingleAgentPlannerBattery, ValidPathsOnFixedInstances)
{
    const std::string planner = GetParam();
    OccupancyGrid wall(6, 4);
    for (int y = 0; y < 3; ++y)
        wall.setBlocked(2, y, true);
    const MapfProblem maze = movingAi("maze-32-32-2", "maze-32-32-2-random-1", 1);
    for (const auto &c : std::vector<NamedProblem>{{"open floor", single(OccupancyGrid(8, 8), {0, 0}, {7, 7})},
                                                   {"around a wall", single(wall, {0, 0}, {5, 0})},
                                                   {"start on the goal", single(OccupancyGrid(3, 3), {1, 1}, {1, 1})},
                                                   {"maze-32-32-2", maze}})
    {
        SCOPED_TRACE(c.name);
        const BatteryRun run = test::runOnce(planner, c.problem, kTimeLimit);
        ASSERT_TRUE(run.exact()) << describe(run);
        const long cost = expectValidPlan(c.name, c.problem, run);
        EXPECT_GE(cost, test::bfsDistance(c.problem.grid, c.problem.starts[0], c.problem.goals[0]));
    }
}

TEST_P(SingleAgentPlannerBattery, StatusOnAnUnreachableGoal)
{
    OccupancyGrid g(6, 6);
    for (int y = 0; y < 6; ++y)
        g.setBlocked(3, y, true);
    const BatteryRun run = test::runOnce(GetParam(), single(g, {0, 0}, {5, 5}), kTimeLimit);
    expectNoSolutionClaimed("wall", run);
    if (PlannerRegistry::instance().info(GetParam()).complete)
    {
        EXPECT_TRUE(provedUnsolvable(run)) << describe(run);
    }
}

TEST_P(SingleAgentPlannerBattery, RejectsMalformedInstances)
{
    OccupancyGrid g(4, 4);
    g.setBlocked(1, 1, true);
    expectRejectedAsMalformed("start in an obstacle", test::runOnce(GetParam(), single(g, {1, 1}, {3, 3}), kTimeLimit));
    expectRejectedAsMalformed("goal in an obstacle", test::runOnce(GetParam(), single(g, {0, 0}, {1, 1}), kTimeLimit));
}

TEST_P(SingleAgentPlannerBattery, HonoursATinyTimeLimit)
{
    OccupancyGrid g(400, 400);  // the goal walled in: a search must exhaust the grid to prove it
    g.setBlocked(398, 399, true);
    g.setBlocked(399, 398, true);
    g.setBlocked(398, 398, true);
    expectTimeLimitHonoured(GetParam(), single(g, {0, 0}, {399, 399}));
    expectTimeLimitHonoured(GetParam(), movingAi("random-64-64-10", "random-64-64-10-random-1", 1));
}

TEST_P(SingleAgentPlannerBattery, AnExpiredConditionYieldsTimeout)
{
    const MapfProblem p = movingAi("random-64-64-10", "random-64-64-10-random-1", 1);
    const BatteryRun run = test::runOnce(GetParam(), p, 0.0);
    EXPECT_EQ(ob::PlannerStatus::StatusType(run.status), ob::PlannerStatus::TIMEOUT) << describe(run);
    expectNoSolutionClaimed("random-64-64-10", run);
}

TEST_P(SingleAgentPlannerBattery, Deterministic)
{
    const MapfProblem p = movingAi("room-32-32-4", "room-32-32-4-random-1", 1);
    expectSameRun(test::runOnce(GetParam(), p, kTimeLimit), test::runOnce(GetParam(), p, kTimeLimit),
                  "two fresh planners");
}

TEST_P(SingleAgentPlannerBattery, ClearThenSolveAgain)
{
    const MapfProblem p = movingAi("room-32-32-4", "room-32-32-4-random-1", 1);
    PlannerUnderTest planner(GetParam(), p);
    const BatteryRun first = planner.solve(kTimeLimit);
    ASSERT_TRUE(first.exact()) << describe(first);
    planner.clear();
    expectSameRun(first, planner.solve(kTimeLimit), "after clear()");
}

INSTANTIATE_TEST_SUITE_P(Registry, SingleAgentPlannerBattery, ::testing::ValuesIn(test::batteryPlannerNames(false)),
                         paramName);
