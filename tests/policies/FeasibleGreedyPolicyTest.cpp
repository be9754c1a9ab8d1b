// The feasible greedy rule: shortest robot-task pairs first over all free robots, only tasks that can still be
// served inside their windows, one robot per task. Checked on corridors where the answer is worked out by hand.
#include <gtest/gtest.h>

#include "allocation/policies/FeasibleGreedyPolicy.h"
#include "allocation/policies/GreedyPolicy.h"
#include "allocation/policies/Policy.h"
#include "core/Episode.h"

namespace
{
    /** A 1 x \e width corridor, travel at 1 cell/s, robots at the centres of \e robotCells. */
    fleet::World corridor(int width, const std::vector<int> &robotCells, std::vector<fleet::Task> tasks)
    {
        fleet::World w;
        w.grid = fleet::OccupancyGrid(width, 1);
        w.planning = w.grid;
        w.travel = std::make_unique<fleet::TravelTimes>(w.planning, 1.0);
        for (int c : robotCells)
            w.starts.push_back({c + 0.5, 0.5, 0});
        w.tasks = std::move(tasks);
        return w;
    }

    fleet::Snapshot snapshotOf(const fleet::World &w, double time)
    {
        fleet::Snapshot s;
        s.time = time;
        s.robots.resize(w.starts.size());
        for (std::size_t i = 0; i < w.starts.size(); ++i)
            s.robots[i].belief.mean = {w.starts[i].x, w.starts[i].y, 0};
        s.tasks.assign(w.tasks.size(), fleet::TaskStatus::Open);
        s.holder.assign(w.tasks.size(), -1);
        return s;
    }

    /** The task each robot is sent to (-1: none). */
    std::vector<int> claims(fleet::Coordinator &policy, const fleet::World &w, const fleet::Snapshot &s)
    {
        policy.reset(w);
        std::vector<int> out;
        for (const auto &p : policy.plan(s))
            out.push_back(p ? p->task : -1);
        return out;
    }

    fleet::Task task(int id, int x, double release, double deadline, double duration)
    {
        return {id, {x, 0}, release, deadline, duration, 10.0, 1.0};
    }
}  // namespace

TEST(FeasibleGreedyPolicy, TheShortestPairIsAssignedFirstWhateverTheRobotOrder)
{
    // Robots at cells 0 and 4, one task at cell 5: the paper's greedy scans robot 0 first and sends it 5 moves;
    // the shortest pair is robot 1, 1 move away.
    const fleet::World w = corridor(9, {0, 4}, {task(0, 5, 0, 100, 1)});
    fleet::GreedyPolicy greedy;
    fleet::FeasibleGreedyPolicy feasible;
    EXPECT_EQ(claims(greedy, w, snapshotOf(w, 0)), (std::vector<int>{0, -1}));
    EXPECT_EQ(claims(feasible, w, snapshotOf(w, 0)), (std::vector<int>{-1, 0}));
}

TEST(FeasibleGreedyPolicy, TasksThatCannotBeFinishedByTheirDeadlineAreSkipped)
{
    // Robot at 0. Task 0 at cell 2: arrival 2 s + 1 s service = 3 s > deadline 2.5 s. Task 1 at cell 6: arrival
    // 6 s, service until 7 s = its deadline (feasible, at the boundary). Task 2 at cell 7: finishes at 8 s > 7.9 s.
    const fleet::World w = corridor(9, {0}, {task(0, 2, 0, 2.5, 1), task(1, 6, 0, 7.0, 1), task(2, 7, 0, 7.9, 1)});
    fleet::GreedyPolicy greedy;
    fleet::FeasibleGreedyPolicy feasible;
    EXPECT_EQ(claims(greedy, w, snapshotOf(w, 0)), (std::vector<int>{0}));
    EXPECT_EQ(claims(feasible, w, snapshotOf(w, 0)), (std::vector<int>{1}));
    // Half a second later task 1 is out of reach too, and nothing is left.
    EXPECT_EQ(claims(feasible, w, snapshotOf(w, 0.5)), (std::vector<int>{-1}));
}

TEST(FeasibleGreedyPolicy, AReleaseLaterThanTheArrivalMeansWaiting)
{
    // Task at cell 3, released at 20 s, 4 s of service, deadline 23.9 s: the robot arrives at 3 s but cannot
    // start before 20 s, so it cannot finish by 23.9 s. With deadline 24 s it can.
    const fleet::World late = corridor(5, {0}, {task(0, 3, 20, 23.9, 4)});
    const fleet::World ok = corridor(5, {0}, {task(0, 3, 20, 24.0, 4)});
    fleet::FeasibleGreedyPolicy feasible;
    EXPECT_EQ(claims(feasible, late, snapshotOf(late, 0)), (std::vector<int>{-1}));
    EXPECT_EQ(claims(feasible, ok, snapshotOf(ok, 0)), (std::vector<int>{0}));
}

TEST(FeasibleGreedyPolicy, HeldTasksAndBusyRobotsAreLeftAlone)
{
    // Robots at 0, 3 and 8; tasks at 1 (held by robot 2), 4 and 7. Robot 2 holds task 0, so only robots 0 and 1
    // are free: pairs (1 move, robot 1, task 1), then robot 0 to task 2 (7 moves).
    const fleet::World w =
        corridor(9, {0, 3, 8}, {task(0, 1, 0, 100, 1), task(1, 4, 0, 100, 1), task(2, 7, 0, 100, 1)});
    fleet::Snapshot s = snapshotOf(w, 0);
    s.tasks[0] = fleet::TaskStatus::Held;
    s.holder[0] = 2;
    s.robots[2].task = 0;
    fleet::FeasibleGreedyPolicy feasible;
    EXPECT_EQ(claims(feasible, w, s), (std::vector<int>{2, 1, -1}));
}

TEST(FeasibleGreedyPolicy, EpisodesAreDeterministicAndServeTasks)
{
    const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), 3);
    auto a = fleet::makePolicy("greedy-feasible", w), b = fleet::makePolicy("greedy-feasible", w);
    EXPECT_EQ(a->name(), "greedy-feasible");
    const auto ra = fleet::runEpisode(w, *a), rb = fleet::runEpisode(w, *b);
    EXPECT_EQ(ra.metrics.distance, rb.metrics.distance);
    EXPECT_EQ(ra.metrics.totalUtility, rb.metrics.totalUtility);
    EXPECT_GT(ra.metrics.tasksCompleted, 0);
}
