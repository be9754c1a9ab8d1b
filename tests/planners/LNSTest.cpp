// LNS: against the brute-force joint-space oracle on random tiny instances (valid plans through the independent
// validator, solved wherever the oracle solves), never worse than its initial plan (LaCAM's first plan, the same
// planner run alone), improvements on a MovingAI instance, the best sum of costs never rising while it runs
// (the progress property sampled from another thread), and prioritized planning as the initial plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <ompl/base/PlannerData.h>

#include "planners/lns/CollisionRepair.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/mapf/MapfSetup.h"
#include "planners/mapf/SolveMapf.h"
#include "planners/registry/PlannerRegistry.h"
#include "tests/planners/support/MapfInstances.h"
#include "tests/planners/support/PlanValidator.h"

using namespace fleet;
using namespace fleet::planners;
namespace ob = ompl::base;

namespace
{
    /** Trial \e trial's random tiny instance: 2, 3 or 4 agents on a 4x3 or 3x3 grid with a few obstacles. */
    MapfProblem tinyInstance(std::mt19937_64 &rng, int trial)
    {
        const int agents = 2 + trial % 3;
        return agents == 2   ? test::randomTiny(rng, 4, 3, 2, 2 + trial % 3)
               : agents == 3 ? test::randomTiny(rng, 3, 3, 3, trial % 2)
                             : test::randomTiny(rng, 3, 3, 4, 1 + trial % 2);
    }

    /** The brute-force optimal sum of costs of a tinyInstance(), or none when it is unsolvable. */
    auto tinyOracle(const MapfProblem &p)
    {
        return test::bruteForceSoc(p.grid, p.starts, p.goals, p.starts.size() == 2 ? 8 : 4);
    }
}  // namespace

TEST(LNS, AgreesWithBruteForceOnRandomTinyInstances)
{
    std::mt19937_64 rng(91);
    int solved = 0, unsolvable = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
        const MapfProblem p = tinyInstance(rng, trial);
        const auto oracle = tinyOracle(p);
        // Odd trials with one fixed neighbourhood size, even ones with adaptive sizes (the default).
        const MapfResult r = test::solveChecked("LNS", p,
                                                {{"anytime", "0"},
                                                 {"iterations", "50"},
                                                 {"adaptive", trial % 2 == 0 ? "1" : "0"},
                                                 {"seed", std::to_string(trial)}},
                                                30.0);
        if (!oracle)
        {
            EXPECT_EQ(r.status, MapfStatus::Infeasible) << "trial " << trial << ": " << r.message;
            ++unsolvable;
            continue;
        }
        ASSERT_TRUE(r.solved()) << "trial " << trial << ": " << r.message;
        EXPECT_GE(r.sumOfCosts, *oracle) << "trial " << trial;
        ++solved;
    }
    EXPECT_GT(solved, 30);
    EXPECT_GT(unsolvable, 2);
}

TEST(LNS, ImprovesOnItsInitialPlanAndNeverWorsensIt)
{
    const MapfProblem p = test::movingAiProblem("random-32-32-10", "random-32-32-10-random-1", 150);
    const MapfResult lacam = test::solveChecked("LaCAM", p, {{"anytime", "0"}, {"guide", "2"}}, 30.0);
    ASSERT_TRUE(lacam.solved()) << lacam.message;
    const MapfResult none =
        test::solveChecked("LNS", p, {{"init", "0"}, {"anytime", "0"}, {"iterations", "0"}, {"guide", "2"}}, 30.0);
    ASSERT_TRUE(none.solved()) << none.message;
    EXPECT_EQ(none.paths, lacam.paths) << "without iterations LNS returns LaCAM's first plan";
    long previous = none.sumOfCosts;
    for (const char *iterations : {"20", "200", "1000"})
    {
        const MapfResult r =
            test::solveChecked("LNS", p, {{"init", "0"}, {"anytime", "0"}, {"iterations", iterations}}, 30.0);
        ASSERT_TRUE(r.solved()) << r.message;
        EXPECT_LE(r.sumOfCosts, previous) << iterations << " iterations (same seed: a continuation)";
        previous = r.sumOfCosts;
    }
    EXPECT_LT(previous, none.sumOfCosts) << "1,000 iterations found nothing better on 150 agents";
}

TEST(LNS, PrioritizedInitialPlan)
{
    const MapfProblem p = test::movingAiProblem("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 200);
    const MapfResult pp = test::solveChecked("PrioritizedPlanning", p, {}, 30.0);
    ASSERT_TRUE(pp.solved()) << pp.message;
    const MapfResult r = test::solveChecked("LNS", p, {{"init", "1"}, {"anytime", "0"}, {"iterations", "300"}}, 30.0);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_LE(r.sumOfCosts, pp.sumOfCosts);
}

TEST(LNS, AnInitialPlanThatGivesUpIsAFailureNotAProof)
{
    // Two agents in a corridor with one passing bay: solvable (one steps into the bay), but prioritized planning
    // in index order plans agent 0 straight through and leaves agent 1 no path. LNS from that initial plan fails
    // and must say it proves nothing; from LaCAM's (complete) it solves the instance.
    MapfProblem p;
    p.grid = OccupancyGrid(5, 2);
    for (int x : {0, 1, 3, 4})
        p.grid.setBlocked(x, 1, true);
    p.starts = {{0, 0}, {4, 0}};
    p.goals = {{4, 0}, {0, 0}};
    const MapfResult prioritized = test::solveChecked("LNS", p, {{"init", "1"}}, 5.0);
    EXPECT_EQ(prioritized.status, MapfStatus::Failed) << prioritized.message;
    EXPECT_NE(prioritized.message.find("gave up"), std::string::npos) << prioritized.message;
    EXPECT_NE(prioritized.message.find("agent 1"), std::string::npos) << prioritized.message;
    const MapfResult lacam = test::solveChecked("LNS", p, {{"init", "0"}, {"anytime", "0"}, {"iterations", "10"}}, 5.0);
    EXPECT_TRUE(lacam.solved()) << lacam.message;
}

TEST(LNS, BestSumOfCostsNeverRisesWhileItRuns)
{
    const MapfProblem p = test::movingAiProblem("random-32-32-10", "random-32-32-10-random-1", 150);
    const MapfOmplProblem problem = makeOmplProblem(p, PlannerSpace::Joint);
    ob::PlannerPtr planner = PlannerRegistry::instance().create("LNS", problem.si);
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    const auto property = planner->getPlannerProgressProperties().at("best sum of costs INTEGER");
    std::atomic<bool> done{false};
    std::vector<long> sampled;
    std::thread sampler(
        [&]
        {
            while (!done)
            {
                sampled.push_back(std::stol(property()));
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        });
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(1.5));
    done = true;
    sampler.join();
    ASSERT_EQ(ob::PlannerStatus::StatusType(status), ob::PlannerStatus::EXACT_SOLUTION);
    long previous = -1;
    for (long s : sampled)
    {
        if (previous >= 0)
        {
            EXPECT_GE(s, 0) << "the best sum of costs went back to none";
            EXPECT_LE(s, previous);
        }
        previous = s;
    }
    ob::PlannerData data(problem.si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties["reported sum of costs INTEGER"], property());
}

// init=2 (collision repair) on random tiny instances with a repair budget (so the outcome does not depend on the
// machine's speed): every plan passes the independent validator (solveChecked) and costs at least the brute-force
// optimum; it never claims a plan where the oracle finds none, and it solves most solvable instances (prioritized
// low levels cannot solve some: those give up after the budget).
TEST(LNS, CollisionRepairInitialPlanAgreesWithBruteForce)
{
    std::mt19937_64 rng(93);
    int solved = 0, solvable = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
        const MapfProblem p = tinyInstance(rng, trial);
        const auto oracle = tinyOracle(p);
        const MapfResult r = test::solveChecked(
            "LNS", p,
            {{"init", "2"}, {"repairs", "200"}, {"anytime", "0"}, {"iterations", "0"}, {"seed", std::to_string(trial)}},
            30.0);
        if (!oracle)
        {
            EXPECT_FALSE(r.solved()) << "trial " << trial << ": a plan for an unsolvable instance";
            continue;
        }
        ++solvable;
        if (!r.solved())
        {
            // Giving up proves nothing: a solvable instance must not be called infeasible.
            EXPECT_EQ(r.status, MapfStatus::Failed) << "trial " << trial << ": " << r.message;
            EXPECT_NE(r.message.find("gave up"), std::string::npos) << "trial " << trial << ": " << r.message;
            continue;
        }
        EXPECT_GE(r.sumOfCosts, *oracle) << "trial " << trial;
        ++solved;
    }
    EXPECT_GT(solvable, 30);
    EXPECT_GE(solved * 10, solvable * 7) << solved << " of " << solvable << " solvable instances solved";
}

// The collision repair's low level may wait longer than its cost limit (w times the shortest path) for an agent that
// passes its goal late: agent 0 stands in a pocket beside its goal in a one-row corridor, agent 1 runs the whole
// corridor through that goal. Agent 0 must wait in the pocket until agent 1 has passed (arrival at step 9 or later,
// nine times its shortest path of 1); with w = 1 and no such allowance the collision cannot be repaired.
TEST(LNS, CollisionRepairWaitsForAnAgentThatPassesItsGoalLate)
{
    OccupancyGrid grid(10, 2);
    for (int x = 0; x < 10; ++x)
        if (x != 1)
            grid.setBlocked(x, 1, true);
    const std::vector<Cell> starts{{1, 1}, {9, 0}}, goals{{1, 0}, {0, 0}};
    const MapfInstance inst = makeInstance(grid, starts, goals);
    CollisionRepairOptions options;
    options.w = 1.0;
    options.maxRepairs = 50;
    for (std::uint64_t seed = 0; seed < 10; ++seed)
    {
        std::mt19937_64 rng(seed);
        CollisionRepairStats stats;
        const JointSearchResult r = collisionRepair(
            inst, options, rng, [] { return false; }, stats);
        ASSERT_EQ(r.outcome, JointSearchResult::Solved) << "seed " << seed << ": " << r.reason;
        std::vector<std::vector<Cell>> paths;
        for (const CellPath &q : r.paths)
        {
            paths.emplace_back();
            for (int c : q)
                paths.back().push_back(inst.graph->cell(c));
        }
        const test::Verdict v = test::validatePlan(grid, starts, goals, paths);
        EXPECT_TRUE(v.valid) << "seed " << seed << ": " << v.error;
        EXPECT_GE(r.paths[0].size(), 10u) << "seed " << seed << ": agent 0 did not wait for agent 1";
    }
}

// init=2 on a warehouse instance dense enough that soft prioritized planning leaves collisions to repair: the
// repaired plan passes the validator, the progress properties count the collisions and repairs, and LNS iterations
// on top of it never make it worse.
TEST(LNS, CollisionRepairOnAWarehouse)
{
    const MapfProblem p = test::movingAiProblem("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 300);
    const MapfOmplProblem problem = makeOmplProblem(p, PlannerSpace::Joint);
    ob::PlannerPtr planner = PlannerRegistry::instance().create("LNS", problem.si);
    planner->params().setParam("init", "2");
    planner->params().setParam("anytime", "0");
    planner->params().setParam("iterations", "0");
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    ASSERT_EQ(ob::PlannerStatus::StatusType(planner->solve(ob::timedPlannerTerminationCondition(60.0))),
              ob::PlannerStatus::EXACT_SOLUTION);
    const auto props = planner->getPlannerProgressProperties();
    EXPECT_GT(std::stol(props.at("initial collisions INTEGER")()), 0) << "nothing to repair: a weaker test";
    EXPECT_GT(std::stol(props.at("collision repairs INTEGER")()), 0);
    const MapfResult init = test::solveChecked("LNS", p, {{"init", "2"}, {"anytime", "0"}, {"iterations", "0"}}, 60.0);
    ASSERT_TRUE(init.solved()) << init.message;
    const MapfResult improved =
        test::solveChecked("LNS", p, {{"init", "2"}, {"anytime", "0"}, {"iterations", "200"}}, 60.0);
    ASSERT_TRUE(improved.solved()) << improved.message;
    EXPECT_LE(improved.sumOfCosts, init.sumOfCosts);
}

// init=3 runs LaCAM and the collision repair and improves the cheaper plan. With anytime off the repair runs after
// LaCAM, so with no iterations the answer is exactly the cheaper of init=0's and init=2's plans (the same seeds),
// whichever it is, and the same on a second run; the adopted time says which one it took. Anytime, the repair runs on
// a second thread.
TEST(LNS, BothInitialPlansSideBySideKeepTheCheaper)
{
    const MapfProblem p = test::movingAiProblem("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 300);
    const std::map<std::string, std::string> fixed{{"anytime", "0"}, {"iterations", "0"}, {"seed", "5"}};
    auto with = [&](const std::string &init)
    {
        std::map<std::string, std::string> params = fixed;
        params["init"] = init;
        return params;
    };
    const MapfResult lacam = test::solveChecked("LNS", p, with("0"), 60.0);
    const MapfResult repaired = test::solveChecked("LNS", p, with("2"), 60.0);
    ASSERT_TRUE(lacam.solved() && repaired.solved()) << lacam.message << " / " << repaired.message;
    ASSERT_NE(lacam.sumOfCosts, repaired.sumOfCosts) << "equal plans: a weaker test";
    for (int run = 0; run < 2; ++run)
    {
        const MapfResult both = test::solveChecked("LNS", p, with("3"), 60.0);
        ASSERT_TRUE(both.solved()) << both.message;
        EXPECT_EQ(both.sumOfCosts, std::min(lacam.sumOfCosts, repaired.sumOfCosts)) << "run " << run;
        const double adopted = std::stod(both.progress.at("collision repair adopted time REAL"));
        EXPECT_EQ(adopted >= 0.0, repaired.sumOfCosts < lacam.sumOfCosts) << "run " << run;
    }
    EXPECT_DOUBLE_EQ(std::stod(lacam.progress.at("collision repair adopted time REAL")), -1.0);
    // Anytime, the repair runs on a second thread: still a valid plan, no worse than LaCAM's.
    const MapfResult anytime = test::solveChecked("LNS", p, {{"init", "3"}, {"seed", "5"}}, 3.0);
    ASSERT_TRUE(anytime.solved()) << anytime.message;
    EXPECT_LE(anytime.sumOfCosts, lacam.sumOfCosts);
}
