// ECBS (both high levels: explicit estimation and focal): every plan valid (independent validator), sum of costs
// within w times the brute-force optimum on random tiny instances and within w times CBS's optimum on MovingAI
// instances, the worked examples, statuses, parameters (determinism: PlannerBatteryTest).
#include <gtest/gtest.h>

#include <random>

#include "core/Error.h"
#include "core/io/MapIO.h"
#include "core/io/MovingAiScenario.h"
#include "planners/mapf/SolveMapf.h"
#include "tests/planners/support/PlanValidator.h"
#include "tests/support/TestData.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    MapfResult solveValid(const MapfProblem &p, const std::map<std::string, std::string> &params, double limit = 10.0)
    {
        MapfResult r = solveMapf("ECBS", p, params, limit);
        if (r.solved())
        {
            const test::Verdict v = test::validatePlan(p.grid, p.starts, p.goals, r.paths);
            EXPECT_TRUE(v.valid) << v.error;
            EXPECT_EQ(v.soc, r.sumOfCosts);
        }
        return r;
    }

    MapfProblem movingAi(const std::string &map, const std::string &scen, std::size_t k)
    {
        const std::string dir = test::movingAiPath("");
        const OccupancyGrid grid = readMovingAiMap(dir + "maps/" + map + ".map");
        const auto agents = scenarioInstance(readMovingAiScenario(dir + "scen/" + scen + ".scen"), k, grid, scen);
        MapfProblem p{grid, {}, {}};
        for (const auto &a : agents)
        {
            p.starts.push_back(a.start);
            p.goals.push_back(a.goal);
        }
        return p;
    }
}  // namespace

TEST(ECBS, WorkedExamples)
{
    const MapfProblem follow{OccupancyGrid(4, 1), {{1, 0}, {0, 0}}, {{3, 0}, {2, 0}}};
    EXPECT_EQ(solveValid(follow, {{"w", "1.5"}}).sumOfCosts, 4);
    const MapfProblem rotate{OccupancyGrid(2, 2), {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{1, 0}, {1, 1}, {0, 1}, {0, 0}}};
    EXPECT_EQ(solveValid(rotate, {{"w", "1.5"}}).sumOfCosts, 4);
    const MapfProblem swap{OccupancyGrid(2, 1), {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}}};
    EXPECT_EQ(solveValid(swap, {}).status, MapfStatus::Infeasible);
    MapfProblem pocket{OccupancyGrid(3, 2), {{1, 0}, {0, 0}}, {{1, 0}, {2, 0}}};
    pocket.grid.setBlocked(0, 1, true);
    pocket.grid.setBlocked(2, 1, true);
    const MapfResult r = solveValid(pocket, {{"w", "1.2"}});
    ASSERT_TRUE(r.solved());
    EXPECT_LE(r.sumOfCosts, static_cast<long>(1.2 * 4));
}

TEST(ECBS, WithinBoundOfBruteForce)
{
    std::mt19937_64 rng(99);
    int compared = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        MapfProblem p{OccupancyGrid(4, 3), {}, {}};
        std::vector<Cell> cells;
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 4; ++x)
                cells.push_back({x, y});
        std::shuffle(cells.begin(), cells.end(), rng);
        p.grid.setBlocked(cells[0].x, cells[0].y, true);
        std::vector<Cell> goals(cells.begin() + 1, cells.end());
        std::shuffle(goals.begin(), goals.end(), rng);
        for (int i = 0; i < 3; ++i)
        {
            p.starts.push_back(cells[static_cast<std::size_t>(i) + 1]);
            p.goals.push_back(goals[static_cast<std::size_t>(i)]);
        }
        const auto optimum = test::bruteForceSoc(p.grid, p.starts, p.goals, 4);
        for (const double w : {1.0, 1.3, 2.0})
            for (const char *highLevel : {"eecbs", "focal"})
            {
                const MapfResult r =
                    solveValid(p, {{"w", std::to_string(w)}, {"high_level", highLevel}}, optimum ? 10.0 : 0.3);
                if (!optimum)
                {
                    EXPECT_FALSE(r.solved());
                    continue;
                }
                ASSERT_TRUE(r.solved()) << r.message;
                EXPECT_GE(r.sumOfCosts, *optimum);
                EXPECT_LE(static_cast<double>(r.sumOfCosts), w * static_cast<double>(*optimum) + 1e-9);
                ++compared;
            }
    }
    EXPECT_GT(compared, 120);
}

TEST(ECBS, WithinBoundOfCbsOnMovingAi)
{
    for (const auto &instance :
         {std::make_pair(std::string("room-32-32-4"), std::string("room-32-32-4-even-10")),
          std::make_pair(std::string("random-32-32-20"), std::string("random-32-32-20-random-1"))})
    {
        const MapfProblem p = movingAi(instance.first, instance.second, 15);
        const MapfResult opt = solveMapf("CBS", p, {}, 20.0);
        ASSERT_TRUE(opt.solved()) << opt.message;
        for (const double w : {1.05, 1.2, 1.5})
            for (const char *highLevel : {"eecbs", "focal"})
            {
                const MapfResult r = solveValid(p, {{"w", std::to_string(w)}, {"high_level", highLevel}});
                ASSERT_TRUE(r.solved()) << r.message;
                EXPECT_GE(r.sumOfCosts, opt.sumOfCosts);
                EXPECT_LE(static_cast<double>(r.sumOfCosts), w * static_cast<double>(opt.sumOfCosts) + 1e-9);
            }
    }
}

TEST(ECBS, Params)
{
    const MapfProblem p = movingAi("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", 30);
    EXPECT_THROW(solveMapf("ECBS", p, {{"w", "0.9"}}, 1.0), InputError);
    EXPECT_THROW(solveMapf("ECBS", p, {{"high_level", "ees"}}, 1.0), InputError);
    EXPECT_TRUE(solveValid(p, {{"w", "1.2"}, {"bypass", "0"}}).solved());
    EXPECT_TRUE(solveValid(p, {{"w", "1.2"}, {"bypass", "0"}, {"high_level", "focal"}}).solved());
}
