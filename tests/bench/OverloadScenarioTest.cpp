// The overload scenario discriminates: its offline optimum is below "every task served" (the sum of p_j u_j over
// all tasks) on most development seeds, while on the default scenario it equals it.
#include <gtest/gtest.h>

#include "bench/report/OfflineOptimum.h"
#include "tests/support/TestData.h"

namespace
{
    /** Episodes among seeds 1..n whose optimum lies below every task served; the optimum never lies above it. */
    int belowEveryTask(const fleet::Scenario &scenario, int n)
    {
        int below = 0;
        for (int seed = 1; seed <= n; ++seed)
        {
            const fleet::World world = fleet::buildWorld(scenario, static_cast<std::uint64_t>(seed));
            double every = 0.0;
            for (const fleet::Task &t : world.tasks)
                every += t.success * t.utility;
            const auto optimum = fleet::offlineOptimum(world);
            EXPECT_TRUE(optimum.has_value()) << seed;
            if (!optimum)
                continue;
            EXPECT_LE(*optimum, every * (1 + 1e-12)) << seed;
            below += *optimum < every * (1 - 1e-9) ? 1 : 0;
        }
        return below;
    }
}  // namespace

TEST(OverloadScenario, TheOptimumIsBelowEveryTaskServedOnMostEpisodes)
{
    const fleet::Scenario overload =
        fleet::loadScenario(fleet::test::sourcePath("data/scenarios/overload-tight-windows.yaml"));
    EXPECT_EQ(overload.taskGenerator.count, 12);
    EXPECT_GE(belowEveryTask(overload, 20), 15);
    EXPECT_EQ(belowEveryTask(fleet::defaultScenario(), 20), 0);
}
