// Windowed planning (window=W: RHCR, Li et al. AAAI 2021) in PrioritizedPlanning, CBS and ECBS: the plan is
// conflict-free at steps 0 .. W by the independent validator, and past W it may conflict (a crossing the window
// does not reach is left to the agents' shortest paths).
#include <gtest/gtest.h>

#include "core/Error.h"
#include "planners/mapf/SolveMapf.h"
#include "tests/planners/support/MapfInstances.h"
#include "tests/planners/support/PlanValidator.h"

using namespace fleet;
using namespace fleet::planners;

namespace
{
    const char *const kWindowed[] = {"PrioritizedPlanning", "CBS", "ECBS"};
}  // namespace

TEST(WindowedPlanning, ACrossingPastTheWindowIsLeftAlone)
{
    // Two agents cross at (2, 2) at t = 2 on their only shortest paths: with window 1 neither sees the other.
    const MapfProblem cross{OccupancyGrid(5, 5), {{0, 2}, {2, 0}}, {{4, 2}, {2, 4}}};
    for (const char *planner : kWindowed)
    {
        SCOPED_TRACE(planner);
        const MapfResult w1 = solveMapf(planner, cross, {{"window", "1"}}, 10.0);
        ASSERT_TRUE(w1.solved()) << w1.message;
        EXPECT_TRUE(test::validatePlan(cross.grid, cross.starts, cross.goals, w1.paths, 1).valid);
        EXPECT_FALSE(test::validatePlan(cross.grid, cross.starts, cross.goals, w1.paths).valid)
            << "beyond the window the paths are the shortest ones, and these cross";
        EXPECT_EQ(w1.sumOfCosts, 8);
        const MapfResult w3 = test::solveChecked(planner, cross, {{"window", "3"}}, 10.0);
        ASSERT_TRUE(w3.solved()) << w3.message;
    }
}

TEST(WindowedPlanning, ConflictFreeWithinTheWindowOnAWarehouse)
{
    for (const char *planner : kWindowed)
    {
        const int agents = std::string(planner) == "CBS" ? 60 : 300;
        const MapfProblem p =
            test::movingAiProblem("warehouse-10-20-10-2-1", "warehouse-10-20-10-2-1-random-1", agents);
        for (const int window : {2, 5, 10})
        {
            SCOPED_TRACE(std::string(planner) + " window " + std::to_string(window));
            const MapfResult r = solveMapf(planner, p, {{"window", std::to_string(window)}}, 60.0);
            ASSERT_TRUE(r.solved()) << r.message;
            const test::Verdict v = test::validatePlan(p.grid, p.starts, p.goals, r.paths, window);
            EXPECT_TRUE(v.valid) << v.error;
            EXPECT_EQ(v.soc, r.sumOfCosts);
        }
    }
}

TEST(WindowedPlanning, BadWindowsAreRejected)
{
    const MapfProblem cross{OccupancyGrid(5, 5), {{0, 2}, {2, 0}}, {{4, 2}, {2, 4}}};
    for (const char *planner : kWindowed)
        EXPECT_THROW(solveMapf(planner, cross, {{"window", "-1"}}, 1.0), InputError) << planner;
    EXPECT_THROW(solveMapf("PrioritizedPlanning", cross, {{"sipp", "0"}, {"window", "3"}}, 1.0), InputError);
}
