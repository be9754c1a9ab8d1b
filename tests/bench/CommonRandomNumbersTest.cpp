// Common random numbers: on one seed every policy sees the same success draw per task, whatever the order in which
// tasks complete, so a task that two policies both serve has the same outcome under both.
#include <gtest/gtest.h>

#include "allocation/policies/Policy.h"
#include "core/Episode.h"
#include "core/Scenario.h"
#include "core/World.h"

namespace
{
    using namespace fleet;

    EpisodeResult runPolicy(const std::string &name, const World &world)
    {
        auto policy = makePolicy(name, world);
        EpisodeOptions options;
        options.record = false;
        return runEpisode(world, *policy, options);
    }
}  // namespace

TEST(CommonRandomNumbers, ATaskServedByTwoPoliciesHasTheSameOutcome)
{
    Scenario sc = defaultScenario();
    sc.taskGenerator.successMin = 0.3;  // many failed draws, so that a mismatch would show
    sc.taskGenerator.successMax = 0.7;
    int both = 0, differentOrder = 0;
    for (std::uint64_t seed = 11; seed < 31; ++seed)
    {
        const World world = buildWorld(sc, seed);
        const EpisodeResult a = runPolicy("greedy", world);
        const EpisodeResult b = runPolicy("scoba-cbs", world);
        for (std::size_t j = 0; j < world.tasks.size(); ++j)
        {
            auto drawn = [](const EpisodeResult &r, std::size_t k) {
                return r.servedBy[k] >= 0 &&
                       (r.taskStatus[k] == TaskStatus::Succeeded || r.taskStatus[k] == TaskStatus::Failed);
            };
            if (!drawn(a, j) || !drawn(b, j))
                continue;  // a missed window or a service cut by the step limit is no success draw
            ++both;
            differentOrder += a.servedBy[j] != b.servedBy[j] ? 1 : 0;
            EXPECT_EQ(a.taskStatus[j], b.taskStatus[j]) << "seed " << seed << " task " << j;
        }
    }
    EXPECT_GT(both, 40);
    EXPECT_GT(differentOrder, 0);  // the pairing holds even when other robots serve the task
}
