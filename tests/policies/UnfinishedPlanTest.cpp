// A plan() call that leaves robots without the new plan they need (a planning budget ran out) marks its
// PlanSource unfinished, and the episode asks again at the next step with the reason Unfinished, so a robot left
// waiting is never forgotten until some other event happens to come. Checked with a coordinator that plans one
// robot per call, and with the coordinated policy under a work budget of one check and a 1 ms wall-clock budget.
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

namespace
{
    /** Runs the coordinated policy on 4 robots and 4 tasks of the default scenario with \e policyYaml. */
    fleet::EpisodeResult runWithBudget(const std::string &policyYaml)
    {
        fleet::Scenario sc = fleet::defaultScenario();
        sc.robotCount = 4;
        sc.taskGenerator.count = 4;
        sc.maxSteps = 400;
        sc.noise.sigmaV = 0.0;
        sc.noise.sigmaOmega = 0.0;
        fleet::World w = fleet::buildWorld(sc, 3);
        w.scenario.policy = YAML::Load(policyYaml);
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
        return fleet::runEpisode(w, policy);
    }

    /** Tasks are served, nothing collides, and every event the budget cut is followed by one at the next step. */
    void expectProgress(const fleet::EpisodeResult &r, const std::string &cut)
    {
        EXPECT_GT(r.metrics.tasksCompleted, 0);
        EXPECT_EQ(r.metrics.collisionEvents, 0);
        for (std::size_t k = 0; k < r.replanEvents.size(); ++k)
            if (r.replanEvents[k].fallback.find(cut) != std::string::npos)
            {
                ASSERT_LT(k + 1, r.replanEvents.size());
                EXPECT_EQ(r.replanEvents[k + 1].step, r.replanEvents[k].step + 1);
                EXPECT_EQ(r.replanEvents[k + 1].reason, fleet::ReplanReason::Unfinished);
            }
    }
}  // namespace

TEST(UnfinishedPlan, AWorkBudgetTooSmallForAnEventStillServesTasks)
{
    // One termination check per event (the same on every machine): before robots left unplanned were asked for
    // again, the start event planned one robot at most and the others stood still for the whole episode.
    const fleet::EpisodeResult r = runWithBudget("{replan: changed, planning_work: 1}");
    expectProgress(r, "planning work budget");
    EXPECT_GT(r.metrics.replans, 4);  // the budget did fire: the robots were planned over several events
}

TEST(UnfinishedPlan, AWallClockBudgetTooSmallForOneRobotStillServesTasks)
{
    // 1 ms can run out inside the allocation or the first robot's search (on a slow or sanitized build it does):
    // the first robot of an event is planned whatever the budget, so the fleet still moves.
    expectProgress(runWithBudget("{replan: changed, planning_budget: 0.001}"), "planning budget");
}
