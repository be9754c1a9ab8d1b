// The greedy A* baseline: determinism for a seed, the nearest-task rule, no task held by two robots.
#include <gtest/gtest.h>

#include "allocation/policies/GreedyPolicy.h"
#include "allocation/policies/Policy.h"
#include "core/Episode.h"

namespace
{
    fleet::EpisodeResult runGreedy(std::uint64_t seed, std::vector<std::pair<int, int>> *claims = nullptr)
    {
        const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), seed);
        auto policy = fleet::makePolicy("greedy", w);
        fleet::EpisodeOptions opt;
        if (claims)
            opt.trace = [claims](const fleet::TraceRow &r) { claims->push_back({r.robot, r.task}); };
        return fleet::runEpisode(w, *policy, opt);
    }
}  // namespace

TEST(GreedyPolicy, EpisodeIsDeterministicForItsSeed)
{
    const auto a = runGreedy(3), b = runGreedy(3), c = runGreedy(4);
    EXPECT_EQ(a.metrics.distance, b.metrics.distance);  // bit for bit
    EXPECT_EQ(a.metrics.totalUtility, b.metrics.totalUtility);
    EXPECT_EQ(a.metrics.collisionSteps, b.metrics.collisionSteps);
    EXPECT_EQ(a.metrics.steps, b.metrics.steps);
    ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
    for (std::size_t i = 0; i < a.trajectories.size(); ++i)
        ASSERT_EQ(a.trajectories[i].back().x, b.trajectories[i].back().x);
    EXPECT_NE(a.metrics.distance, c.metrics.distance);
    EXPECT_GT(a.metrics.tasksCompleted, 0);
}

TEST(GreedyPolicy, NoTaskIsHeldByTwoRobotsAtOnce)
{
    std::vector<std::pair<int, int>> claims;
    const auto r = runGreedy(2, &claims);
    const int robots = 4;
    for (std::size_t k = 0; k < claims.size(); k += robots)
        for (int a = 0; a < robots; ++a)
            for (int b = a + 1; b < robots; ++b)
                if (claims[k + a].second >= 0)
                {
                    ASSERT_NE(claims[k + a].second, claims[k + b].second) << "row " << k;
                }
    EXPECT_GT(r.metrics.replans, 1);
}

TEST(GreedyPolicy, FreeRobotClaimsItsNearestOpenTask)
{
    fleet::World w;
    w.grid = fleet::OccupancyGrid(9, 1);
    w.planning = w.grid;
    w.travel = std::make_unique<fleet::TravelTimes>(w.planning, 1.0);
    w.starts = {{0.5, 0.5, 0}, {8.5, 0.5, 0}};
    w.tasks = {{0, {3, 0}, 0, 100, 1, 1, 1}, {1, {5, 0}, 0, 100, 1, 1, 1}, {2, {7, 0}, 0, 100, 1, 1, 1}};
    fleet::GreedyPolicy g;
    g.reset(w);
    fleet::Snapshot s;
    s.robots.resize(2);
    s.robots[0].belief.mean = {0.5, 0.5, 0};
    s.robots[1].belief.mean = {8.5, 0.5, 0};
    s.tasks.assign(3, fleet::TaskStatus::Open);
    s.holder.assign(3, -1);
    const auto plans = g.plan(s);
    ASSERT_TRUE(plans[0] && plans[1]);
    EXPECT_EQ(plans[0]->task, 0);  // 3 moves, against 5 and 7
    EXPECT_EQ(plans[1]->task, 2);  // 1 move
    EXPECT_EQ(plans[0]->cells.size(), 4u);
    EXPECT_EQ(plans[0]->waypoints.size(), 3u);
    s.tasks[0] = fleet::TaskStatus::Held;  // once task 0 is taken, robot 0's nearest is task 1
    s.robots[1].task = 2;
    EXPECT_EQ(g.plan(s)[0]->task, 1);
}
