// A plan() call that leaves robots without the new plan they need (a planning budget ran out) marks its
// PlanSource unfinished, and the episode asks again at the next step with the reason Unfinished, so a robot left
// waiting is never forgotten until some other event happens to come. Checked with a coordinator that plans one
// robot per call, and with the coordinated policy under a budget too small for one event.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "allocation/policies/CoordinatedPolicy.h"
#include "core/Episode.h"
#include "core/Scenario.h"

namespace
{
    /** Gives each call's first robot without a plan a one-waypoint plan at its start cell, and says unfinished while
        a robot is still without one. */
    class OnePerCall : public fleet::Coordinator
    {
    public:
        std::string name() const override
        {
            return "one-per-call";
        }
        void reset(const fleet::World &world) override
        {
            planned_.assign(world.starts.size(), 0);
            starts_ = world.starts;
        }
        std::vector<std::optional<fleet::RobotPlan>> plan(const fleet::Snapshot &s) override
        {
            std::vector<std::optional<fleet::RobotPlan>> out(s.robots.size());
            for (std::size_t i = 0; i < s.robots.size(); ++i)
                if (!planned_[i])
                {
                    planned_[i] = 1;
                    fleet::RobotPlan p;
                    p.waypoints.push_back({std::floor(starts_[i].x) + 0.5, std::floor(starts_[i].y) + 0.5});
                    out[i] = p;
                    break;
                }
            unfinished_ = std::find(planned_.begin(), planned_.end(), 0) != planned_.end();
            return out;
        }
        fleet::PlanSource lastPlanSource() const override
        {
            fleet::PlanSource s;
            s.unfinished = unfinished_;
            return s;
        }

    private:
        std::vector<char> planned_;
        std::vector<fleet::Pose> starts_;
        bool unfinished_{false};
    };
}  // namespace

TEST(UnfinishedPlan, TheEpisodeAsksAgainAtTheNextStepUntilEveryRobotHasAPlan)
{
    fleet::Scenario sc = fleet::defaultScenario();
    sc.robotCount = 5;
    sc.maxSteps = 50;
    const fleet::World w = fleet::buildWorld(sc, 1);
    OnePerCall coordinator;
    const fleet::EpisodeResult r = fleet::runEpisode(w, coordinator);
    // The start, then one Unfinished event per step for the four robots still without a plan, then nothing more
    // (no task is served: the robots only hold their cells).
    ASSERT_GE(r.replanEvents.size(), 5u);
    EXPECT_EQ(r.replanEvents[0].reason, fleet::ReplanReason::Start);
    for (std::size_t k = 1; k < 5; ++k)
    {
        EXPECT_EQ(r.replanEvents[k].reason, fleet::ReplanReason::Unfinished) << k;
        EXPECT_EQ(r.replanEvents[k].step, static_cast<int>(k)) << k;
    }
    for (std::size_t k = 5; k < r.replanEvents.size(); ++k)
        EXPECT_NE(r.replanEvents[k].reason, fleet::ReplanReason::Unfinished) << k;
    EXPECT_STREQ(fleet::toString(fleet::ReplanReason::Unfinished), "unfinished");
}

TEST(UnfinishedPlan, ABudgetTooSmallForAnEventStillServesTasks)
{
    // With a 1 ms budget the allocation alone can spend it: before robots left unplanned were asked for again, the
    // start event planned nobody and the fleet stood still for the whole episode.
    fleet::Scenario sc = fleet::defaultScenario();
    sc.robotCount = 4;
    sc.taskGenerator.count = 4;
    sc.maxSteps = 400;
    sc.noise.sigmaV = 0.0;
    sc.noise.sigmaOmega = 0.0;
    fleet::World w = fleet::buildWorld(sc, 3);
    w.scenario.policy = YAML::Load("{replan: changed, planning_budget: 0.001}");
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    const fleet::EpisodeResult r = fleet::runEpisode(w, policy);
    EXPECT_GT(r.metrics.tasksCompleted, 0);
    EXPECT_EQ(r.metrics.collisionEvents, 0);
    // Every event whose budget ran out is followed by an Unfinished event at the next step.
    for (std::size_t k = 0; k < r.replanEvents.size(); ++k)
        if (r.replanEvents[k].fallback.find("planning budget") != std::string::npos)
        {
            ASSERT_LT(k + 1, r.replanEvents.size());
            EXPECT_EQ(r.replanEvents[k + 1].step, r.replanEvents[k].step + 1);
        }
}
