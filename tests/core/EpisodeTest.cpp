// The episode loop's rules and metrics on a hand-built episode whose figures are computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/Episode.h"
#include "tests/support/NarrowingLocalizer.h"

namespace
{
    /** Gives robot 0 one scripted route to task 0 at the start, nothing else. */
    class ScriptedCoordinator : public fleet::Coordinator
    {
    public:
        std::string name() const override
        {
            return "scripted";
        }
        void reset(const fleet::World &) override
        {
        }
        std::vector<std::optional<fleet::RobotPlan>> plan(const fleet::Snapshot &s) override
        {
            ++calls;
            std::vector<std::optional<fleet::RobotPlan>> out(s.robots.size());
            if (s.reason == fleet::ReplanReason::Start)
            {
                fleet::RobotPlan p;
                p.task = 0;
                for (int x = 2; x <= 5; ++x)
                    p.waypoints.push_back({x + 0.5, 1.5});
                out[0] = p;
            }
            return out;
        }
        /** Every second plan() call reports a fallback (the second, fourth, ...). */
        fleet::PlanSource lastPlanSource() const override
        {
            if (calls % 2 == 0)
                return {"backup", "planner timeout (test)"};
            return {"main", ""};
        }
        int calls{0};
    };

    /** A 10 x 3 corridor with walls above and below; robot 0 at (1.5, 1.5) heading +x, robot 1 idle at
        (3.5, 1.5). k_v = 10 and dt = 0.1 make robot 0 move exactly 0.1 per step until it is within 0.1 of the
        last waypoint. */
    fleet::World corridor()
    {
        fleet::World w;
        w.grid = fleet::OccupancyGrid(10, 3);
        for (int x = 0; x < 10; ++x)
        {
            w.grid.setBlocked(x, 0, true);
            w.grid.setBlocked(x, 2, true);
        }
        w.planning = w.grid;
        w.travel = std::make_unique<fleet::TravelTimes>(w.planning, 1.0);
        fleet::Scenario &sc = w.scenario;
        sc.dt = 0.1;
        sc.maxSteps = 500;
        sc.noise = {0.0, 0.0};
        sc.limits.vMax = 1.0;
        sc.limits.radius = 0.3;
        sc.limits.deltaMin = 0.75;
        sc.controller.kV = 10.0;
        sc.controller.waypointTolerance = 0.3;
        sc.controller.arrivalTolerance = 0.25;
        w.starts = {{1.5, 1.5, 0.0}, {3.5, 1.5, 0.0}};
        fleet::Task served{0, {5, 1}, 0.0, 100.0, 1.0, 10.0, 1.0};
        fleet::Task missed{1, {8, 1}, 0.0, 2.0, 1.0, 5.0, 1.0};
        w.tasks = {served, missed};
        return w;
    }
}  // namespace

TEST(Episode, HandBuiltEpisodeMetricsMatchHandComputation)
{
    const fleet::World w = corridor();
    ScriptedCoordinator c;
    const auto r = fleet::runEpisode(w, c);
    const auto &m = r.metrics;
    // Robot 0 drives 38 steps of 0.1 (it is within the 0.25 arrival tolerance when 0.2 short of 5.5), then
    // serves from t = 3.8 for 1 s: the service completes at step 48, so the episode has 49 steps.
    EXPECT_NEAR(m.distance, 3.8, 1e-9);
    EXPECT_EQ(m.tasksCompleted, 1);
    EXPECT_DOUBLE_EQ(m.totalUtility, 10.0);
    EXPECT_EQ(m.steps, 49);
    EXPECT_EQ(m.finishStep, 49);
    EXPECT_NEAR(m.utilityPerDistance, 10.0 / 3.8, 1e-9);
    EXPECT_NEAR(m.utilityPerStep, 10.0 / 49, 1e-12);
    // 49 steps of 0.1 s are 4.9 / 60 simulated minutes; every task is resolved, none open.
    EXPECT_NEAR(m.throughputPerMinute, 1 / (4.9 / 60), 1e-9);
    EXPECT_NEAR(m.utilityPerMinute, 10 / (4.9 / 60), 1e-9);
    EXPECT_EQ(m.openTasksAtEnd, 0);
    // Task 1 (deadline 2, duration 1) can no longer finish once t > 1: expired, a deadline miss.
    EXPECT_EQ(m.deadlineMisses, 1);
    EXPECT_EQ(r.taskStatus[1], fleet::TaskStatus::Expired);
    EXPECT_EQ(r.taskStatus[0], fleet::TaskStatus::Succeeded);
    EXPECT_EQ(r.servedBy[0], 0);
    // Robot 0 passes robot 1 at x = 3.5: separation < 0.75 for x in {2.8, ..., 4.2}, 15 steps, one contact.
    EXPECT_EQ(m.collisionSteps, 15);
    EXPECT_EQ(m.collisionEvents, 1);
    EXPECT_EQ(m.obstacleHits, 0);
    // Replans: the start, and the expiry of task 1 (the completion ends the episode before another replan).
    EXPECT_EQ(c.calls, 2);
    ASSERT_EQ(r.replanEvents.size(), 2u);
    EXPECT_EQ(r.replanEvents[0].step, 0);
    EXPECT_EQ(r.replanEvents[0].reason, fleet::ReplanReason::Start);
    // Task 1 expires in the first step whose time t = step * dt makes t + 1 > 2, step 11; the policy replans then.
    EXPECT_EQ(r.replanEvents[1].reason, fleet::ReplanReason::TaskResolved);
    EXPECT_EQ(r.replanEvents[1].step, 11);
    EXPECT_GE(r.replanEvents[1].planningSeconds, 0.0);
    ASSERT_EQ(r.trajectories[0].size(), 49u);
    EXPECT_NEAR(r.trajectories[0].back().x, 5.3, 1e-9);
}

TEST(Episode, FailedSuccessDrawCountsAsFailureNotCompletion)
{
    fleet::World w = corridor();
    w.tasks[0].success = 0.0;
    ScriptedCoordinator c;
    const auto r = fleet::runEpisode(w, c);
    EXPECT_EQ(r.metrics.tasksCompleted, 0);
    EXPECT_EQ(r.metrics.tasksFailed, 1);
    EXPECT_EQ(r.taskStatus[0], fleet::TaskStatus::Failed);
    EXPECT_DOUBLE_EQ(r.metrics.utilityPerStep, 0.0);
}

namespace
{
    /** The first step at which robot 0 (driving along +x) has left its start, with its belief narrowing by
        0.001 a step from the standard deviations \e sdX0 (along its way) and \e sdY0 (across it). */
    int firstMove(const fleet::World &w, double sdX0, double sdY0, double sdTheta0 = 0.001)
    {
        ScriptedCoordinator c;
        fleet::EpisodeOptions options;
        options.record = true;
        options.localizer = [=](int, const fleet::Pose &start)
        { return std::make_unique<fleet::test::NarrowingLocalizer>(start, sdX0, sdY0, 0.001, sdTheta0); };
        const auto r = fleet::runEpisode(w, c, options);
        const auto &path = r.trajectories[0];
        for (std::size_t k = 0; k < path.size(); ++k)
            if (std::hypot(path[k].x - w.starts[0].x, path[k].y - w.starts[0].y) > 1e-9)
                return static_cast<int>(k);
        return -1;
    }
}  // namespace

TEST(Episode, BesideWallsARobotWaitsForABeliefNarrowEnoughForItsClearance)
{
    // The corridor leaves a disc of radius 0.3 a clearance of 0.5 - 0.3 = 0.2 cells to the walls: the robot may
    // translate once its standard deviation across the corridor at the end of its first move, sqrt(sd_y^2 + 1^2
    // sd_theta^2), is at most 0.2 / 4 = 0.05 (sd_y = 0.1 - 0.001 k at step k: from k = 50 or 51 on, as the robot's
    // start lies a little off its cell's centre), then 1 s (10 steps) of settling. Without walls the 0.1 it starts
    // with is under 0.15: it sets off at once.
    const fleet::World walled = corridor();
    const int walledMove = firstMove(walled, 0.1, 0.1);
    EXPECT_GE(walledMove, 50 + 10);
    EXPECT_LE(walledMove, 51 + 10 + 3);
    // Sure across the corridor but not of its heading: the heading's error over the cell ahead counts too (sd_y 0.02
    // and sd_theta 0.06, both narrowing by 0.001 a step: within 0.05 from k = 10 or 11 on; with the position alone
    // it would set off at once).
    const int headingMove = firstMove(walled, 0.02, 0.02, 0.06);
    EXPECT_GE(headingMove, 10 + 10);
    EXPECT_LE(headingMove, 11 + 10 + 3);
    // Uncertain along the corridor only (0.1 < 0.15): it sets off at once.
    const int alongMove = firstMove(walled, 0.1, 0.02);
    EXPECT_GE(alongMove, 0);
    EXPECT_LE(alongMove, 3);
    fleet::World open = corridor();  // without its walls: the map's edge is 1.5 cells from the centre line
    open.grid = fleet::OccupancyGrid(10, 3);
    open.planning = open.grid;
    open.travel = std::make_unique<fleet::TravelTimes>(open.planning, 1.0);
    const int openMove = firstMove(open, 0.1, 0.1);
    EXPECT_GE(openMove, 0);
    EXPECT_LE(openMove, 3);
}

TEST(Episode, ObstacleHitRevertsThePose)
{
    fleet::World w = corridor();
    w.starts[0].theta = M_PI / 2;  // facing the wall above: the controller turns, but first steps hit nothing
    w.scenario.controller.headingScaling = false;  // drive while turning: the first steps go into the wall
    w.scenario.controller.headingGate = M_PI;
    w.scenario.controller.kV = 1.0;
    w.starts[0].y = 1.6;
    ScriptedCoordinator c;
    const auto r = fleet::runEpisode(w, c);
    EXPECT_GT(r.metrics.obstacleHits, 0);
    for (const auto &p : r.trajectories[0])
        ASSERT_GE(p.y, 1.3 - 1e-9);  // the disc never enters the wall cells (rows 0 and 2)
}

TEST(Episode, ReplanEventsRecordThePlannerAndTheFallbackAndCountTheFallbacks)
{
    const fleet::World w = corridor();
    ScriptedCoordinator c;
    const auto r = fleet::runEpisode(w, c);
    ASSERT_EQ(r.replanEvents.size(), 2u);  // the start and the expiry of task 1 (see the hand-built episode)
    EXPECT_EQ(r.replanEvents[0].planner, "main");
    EXPECT_EQ(r.replanEvents[0].fallback, "");
    EXPECT_EQ(r.replanEvents[1].planner, "backup");
    EXPECT_EQ(r.replanEvents[1].fallback, "planner timeout (test)");
    EXPECT_EQ(r.metrics.plannerFallbacks, 1);
}
