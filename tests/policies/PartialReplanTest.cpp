// The coordinated policy with `policy.replan: changed` (only the robots an event changes are replanned, the others
// keep their plans and their progress in the action dependency graph), driven by a discrete-event executor that
// stretches every move by a random factor of 1 to 10 of its nominal duration. The executed moves are checked by
// support/ExecutedOrderChecker.h, which shares no code with the executor or the policy: no two robots ever share a
// cell or swap cells, and every robot's moves follow the cells of the plan in force. Every task is served (no
// deadlock), and events keep most robots' plans.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>

#include "allocation/policies/CoordinatedPolicy.h"
#include "core/Episode.h"
#include "core/Scenario.h"
#include "estimation/EkfLocalizer.h"
#include "tests/policies/support/ExecutedOrderChecker.h"
#include "tests/support/TestData.h"

namespace
{
    using fleet::Cell;

    struct Bot
    {
        Cell cell;
        fleet::RobotPlan plan;
        bool hasPlan{false};
        std::size_t waypoint{0};
        bool moving{false};
        Cell to;
        double begin{0.0}, end{0.0};
        bool serving{false};
        double busyUntil{0.0};
        int task{-1};
        double waitingSince{-1.0};
        bool blockedReported{false};
    };

    struct Outcome
    {
        std::string check;   ///< the checker's verdict
        int served{0};       ///< tasks served
        int events{0};       ///< plan() calls
        int keptPlans{0};    ///< (event, robot) pairs, robot not serving, that kept its plan
        int newPlans{0};     ///< plans issued
        std::string broken;  ///< an executor-side assumption that failed
        int unplanned{0};    ///< robots SIPP found no path for (they waited without a task)
    };

    fleet::World smallWarehouse(std::uint64_t seed, const std::string &policyYaml)
    {
        fleet::Scenario sc = fleet::defaultScenario();
        sc.robotCount = 8;
        sc.taskGenerator.count = 24;
        sc.taskGenerator.releaseMax = 120.0;
        sc.revealAtRelease = true;
        fleet::World w = fleet::buildWorld(sc, seed);
        for (fleet::Task &t : w.tasks)
            t.deadline = 1e6;  // no expiry: every task must be served
        w.scenario.policy = YAML::Load(policyYaml);
        return w;
    }

    /** Runs the policy on \e w with every move stretched by a factor drawn uniformly from [1, maxDelay]. */
    Outcome execute(const fleet::World &w, double maxDelay, std::uint64_t seed)
    {
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
        policy.reset(w);
        const std::size_t n = w.starts.size();
        const double v = w.scenario.limits.nominalSpeed;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> stretch(1.0, maxDelay);
        std::vector<Bot> bots(n);
        std::vector<std::vector<Cell>> visited(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            bots[i].cell = {static_cast<int>(std::floor(w.starts[i].x)), static_cast<int>(std::floor(w.starts[i].y))};
            visited[i] = {bots[i].cell};
        }
        std::vector<fleet::TaskStatus> status(w.tasks.size(), fleet::TaskStatus::Hidden);
        std::vector<int> holder(w.tasks.size(), -1);
        std::vector<fleet::testing::MoveEvent> log;
        Outcome out;
        const double dt = 0.1;
        bool pending = true;
        fleet::ReplanReason reason = fleet::ReplanReason::Start;
        auto centreOf = [](const Cell &c) { return Eigen::Vector3d(c.x + 0.5, c.y + 0.5, 0.0); };
        for (int step = 0; step < 200000 && out.served < static_cast<int>(w.tasks.size()); ++step)
        {
            const double t = step * dt;
            for (std::size_t j = 0; j < w.tasks.size(); ++j)
                if (status[j] == fleet::TaskStatus::Hidden && t >= w.tasks[j].release)
                {
                    status[j] = fleet::TaskStatus::Open;
                    pending = true;
                    reason = std::min(reason, fleet::ReplanReason::TaskReleased);
                }
            if (pending)
            {
                fleet::Snapshot snap;
                snap.step = step;
                snap.time = t;
                snap.reason = reason;
                snap.tasks = status;
                snap.holder = holder;
                for (const Bot &b : bots)
                {
                    fleet::RobotView view;
                    view.belief.mean = centreOf(b.cell);
                    if (b.moving)  // part of the way to the next cell
                    {
                        const double f = std::min(0.4, (t - b.begin) / (b.end - b.begin));
                        view.belief.mean += f * (centreOf(b.to) - centreOf(b.cell));
                    }
                    view.task = b.task;
                    view.busyUntil = b.busyUntil;
                    view.waypoint = b.waypoint;
                    view.activity = b.serving               ? fleet::RobotActivity::Serving
                                    : b.moving              ? fleet::RobotActivity::Moving
                                    : b.waitingSince >= 0.0 ? fleet::RobotActivity::Waiting
                                    : b.hasPlan             ? fleet::RobotActivity::Moving
                                                            : fleet::RobotActivity::Idle;
                    snap.robots.push_back(view);
                }
                pending = false;
                reason = fleet::ReplanReason::Blocked;
                auto plans = policy.plan(snap);
                ++out.events;
                for (std::size_t i = 0; i < n; ++i)
                {
                    Bot &b = bots[i];
                    if (b.serving)
                        continue;
                    if (!plans[i])
                    {
                        out.keptPlans += b.hasPlan ? 1 : 0;
                        continue;
                    }
                    ++out.newPlans;
                    fleet::RobotPlan &p = *plans[i];
                    const std::size_t offset = p.cells.size() - p.waypoints.size();
                    if (p.cells.empty() || p.cells[offset] != (b.moving ? b.to : b.cell))
                        out.broken = "robot " + std::to_string(i) + " planned from a cell it does not hold";
                    if (p.task != b.task)
                    {
                        if (p.task >= 0)
                        {
                            if (status[static_cast<std::size_t>(p.task)] != fleet::TaskStatus::Open)
                                out.broken = "a plan claimed a task that is not open";
                            status[static_cast<std::size_t>(p.task)] = fleet::TaskStatus::Held;
                            holder[static_cast<std::size_t>(p.task)] = static_cast<int>(i);
                        }
                        if (b.task >= 0)
                        {
                            status[static_cast<std::size_t>(b.task)] = fleet::TaskStatus::Open;
                            holder[static_cast<std::size_t>(b.task)] = -1;
                        }
                        b.task = p.task;
                    }
                    b.plan = std::move(p);
                    b.hasPlan = true;
                    b.waypoint = 0;
                    b.waitingSince = -1.0;
                    b.blockedReported = false;
                }
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                Bot &b = bots[i];
                const int r = static_cast<int>(i);
                if (b.serving)
                {
                    if (t >= b.busyUntil)
                    {
                        status[static_cast<std::size_t>(b.task)] = fleet::TaskStatus::Succeeded;
                        holder[static_cast<std::size_t>(b.task)] = -1;
                        ++out.served;
                        const Cell here = b.cell;
                        b = Bot();
                        b.cell = here;
                        pending = true;
                        reason = std::min(reason, fleet::ReplanReason::TaskResolved);
                    }
                    continue;
                }
                if (b.moving)
                {
                    if (t < b.end)
                        continue;
                    log.push_back({b.begin, b.end, r, b.cell, b.to});
                    b.cell = b.to;
                    visited[i].push_back(b.cell);
                    b.moving = false;
                    policy.reached(r, b.waypoint);
                    ++b.waypoint;
                }
                if (!b.hasPlan)
                    continue;
                const std::size_t offset = b.plan.cells.size() - b.plan.waypoints.size();
                while (b.waypoint < b.plan.waypoints.size() && b.plan.cells[b.waypoint + offset] == b.cell)
                {
                    if (!policy.mayProceed(r, b.waypoint, {}))
                        out.broken = "a robot may not proceed to the cell it is in";
                    policy.reached(r, b.waypoint);
                    ++b.waypoint;
                }
                if (b.waypoint < b.plan.waypoints.size())
                {
                    if (policy.mayProceed(r, b.waypoint, {}))
                    {
                        b.moving = true;
                        b.to = b.plan.cells[b.waypoint + offset];
                        b.begin = t;
                        b.end = t + stretch(rng) / v;
                        b.waitingSince = -1.0;
                        b.blockedReported = false;
                    }
                    else
                    {
                        if (b.waitingSince < 0.0)
                            b.waitingSince = t;
                        if (t - b.waitingSince > 30.0 && !b.blockedReported)
                        {
                            b.blockedReported = true;
                            pending = true;
                        }
                    }
                    continue;
                }
                if (b.task >= 0 && w.tasks[static_cast<std::size_t>(b.task)].cell == b.cell)
                {
                    b.serving = true;
                    b.busyUntil = t + w.tasks[static_cast<std::size_t>(b.task)].duration;
                    status[static_cast<std::size_t>(b.task)] = fleet::TaskStatus::InService;
                }
            }
        }
        fleet::testing::CellPlan executed;
        for (std::size_t i = 0; i < n; ++i)
        {
            executed.cells.push_back(visited[i]);
            std::vector<double> steps(visited[i].size());
            for (std::size_t k = 0; k < steps.size(); ++k)
                steps[k] = static_cast<double>(k);
            executed.steps.push_back(steps);
        }
        out.check = fleet::testing::checkExecution(executed, log, true, false);
        out.unplanned = policy.unplannedRobots();
        return out;
    }
}  // namespace

TEST(PartialReplan, DelaysOfUpToTenTimesAMoveKeepEveryCellHeldByOneRobotAndEveryTaskIsServed)
{
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u})
    {
        const fleet::World w = smallWarehouse(seed, "{replan: changed, planning_budget: 30}");
        const Outcome o = execute(w, 10.0, seed);
        EXPECT_EQ(o.check, "") << "seed " << seed;
        EXPECT_EQ(o.broken, "") << "seed " << seed;
        EXPECT_EQ(o.served, static_cast<int>(w.tasks.size())) << "seed " << seed;
        EXPECT_GT(o.keptPlans, o.newPlans) << "seed " << seed;  // most robots keep their plans at an event
    }
}

TEST(PartialReplan, WindowedReservationsKeepTheSameGuarantees)
{
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        const fleet::World w = smallWarehouse(seed, "{replan: changed, planning_budget: 30, window: 4}");
        const Outcome o = execute(w, 10.0, seed);
        EXPECT_EQ(o.check, "") << "seed " << seed;
        EXPECT_EQ(o.broken, "") << "seed " << seed;
        EXPECT_EQ(o.served, static_cast<int>(w.tasks.size())) << "seed " << seed;
    }
}

TEST(PartialReplan, ABoundedAllocationServesEveryTaskEvenWhereTasksShareACell)
{
    // policy.candidates: robots an allocation left without a task take part again only when a task opens near
    // them; a task in the cell of a busy robot's task waits for that robot to leave. Every task must still be
    // served, and no robot is ever sent into a cell a kept plan holds (SIPP would find no path).
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        fleet::World w = smallWarehouse(seed, "{replan: changed, planning_budget: 30, candidates: 2}");
        for (std::size_t j = 1; j < w.tasks.size(); j += 4)
            w.tasks[j].cell = w.tasks[j - 1].cell;  // pairs of tasks in one cell
        const Outcome o = execute(w, 10.0, seed);
        EXPECT_EQ(o.check, "") << "seed " << seed;
        EXPECT_EQ(o.broken, "") << "seed " << seed;
        EXPECT_EQ(o.served, static_cast<int>(w.tasks.size())) << "seed " << seed;
        EXPECT_EQ(o.unplanned, 0) << "seed " << seed;
    }
}

TEST(PartialReplan, LifelongEpisodesWithNoiseAndTheGatedEkfHaveNoContacts)
{
    fleet::Scenario sc = fleet::loadScenario(fleet::test::sourcePath("data/scenarios/lifelong-warehouse.yaml"));
    sc.robotCount = 40;
    sc.stream.horizon = 60.0;
    sc.maxSteps = 600;
    for (std::uint64_t seed : {1u, 2u})
    {
        const fleet::World w = fleet::buildWorld(sc, seed);
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
        fleet::EpisodeOptions options;
        options.record = false;
        options.localizer = fleet::estimation::scenarioLocalizerFactory(w);
        const fleet::EpisodeResult r = fleet::runEpisode(w, policy, options);
        EXPECT_EQ(policy.replanScope(), fleet::CoordinatedPolicy::ReplanScope::Changed);
        EXPECT_EQ(r.metrics.collisionEvents, 0) << "seed " << seed;
        EXPECT_EQ(r.metrics.obstacleHits, 0) << "seed " << seed;
        EXPECT_GT(r.metrics.replans, 5) << "seed " << seed;
    }
}

TEST(PartialReplan, PolicyOptionsAreCheckedWithFileLineAndField)
{
    fleet::World w = smallWarehouse(1, "{replan: sometimes}");
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.replan", "changed"});
    w.scenario.policy = YAML::Load("{planning_budget: 0}");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.planning_budget"});
    w.scenario.policy = YAML::Load("{window: -2}");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.window"});
    w.scenario.policy = YAML::Load("{candidates: 1.5}");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.candidates"});
    w.scenario.policy = YAML::Load("{allocation_budget: -1}");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.allocation_budget"});
}

TEST(PartialReplan, AnAllocationBudgetThatRunsOutIsCountedAndTheEpisodeGoesOn)
{
    // An allocation budget spent before the allocator starts: every allocation runs to it and is counted. SCoBA
    // and CBBA stop there (CBBA's first round always runs; SCoBA then keeps CBBA's plan), and the events the clock
    // cut are also counted as outcomes that depend on the machine's speed; the ratio rule is one pass and cannot
    // stop, so its events are counted as over the budget only. Tasks are still served, without contacts.
    for (const char *allocator : {"scoba", "cbba", "ratio"})
    {
        const fleet::World w = smallWarehouse(5, "{replan: changed, allocation_budget: 0.000000001}");
        fleet::CoordinatedPolicy policy("p", {allocator, {}}, {"PMCBS", {}});
        fleet::EpisodeOptions options;
        const fleet::EpisodeResult r = fleet::runEpisode(w, policy, options);
        EXPECT_GT(r.metrics.allocationBudgetCuts, 0) << allocator;
        EXPECT_EQ(r.metrics.allocationBudgetCuts, policy.allocationBudgetCuts()) << allocator;
        if (std::string(allocator) == "ratio")
        {
            EXPECT_EQ(r.metrics.budgetWallOverruns, 0) << allocator;
        }
        else
        {
            EXPECT_GT(r.metrics.budgetWallOverruns, 0) << allocator;  // the clock cut some of them
        }
        EXPECT_GT(r.metrics.tasksCompleted, 0) << allocator;
        EXPECT_EQ(r.metrics.collisionEvents, 0) << allocator;
        EXPECT_EQ(r.metrics.obstacleHits, 0) << allocator;
    }
    // A budget no allocation reaches counts nothing.
    const fleet::World w = smallWarehouse(5, "{replan: changed, allocation_budget: 60}");
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    const fleet::EpisodeResult r = fleet::runEpisode(w, policy, fleet::EpisodeOptions());
    EXPECT_EQ(r.metrics.allocationBudgetCuts, 0);
    EXPECT_GT(r.metrics.tasksCompleted, 0);
}

namespace
{
    /** Runs scoba-cbs on \e w (noise on, steering by the truth), recording trajectories. */
    fleet::EpisodeResult runRecorded(const fleet::World &w)
    {
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
        fleet::EpisodeOptions options;
        options.record = true;
        return fleet::runEpisode(w, policy, options);
    }
}  // namespace

TEST(PartialReplan, AWorkBudgetThatFiresGivesTheSameEpisodeTwice)
{
    // A work budget small enough to cut planning short at some events, and wall-clock caps far above what the
    // planning and the allocation take (under the sanitizers too): every cut is made by the count of termination
    // checks, so two runs are identical.
    for (const char *yaml : {"{replan: changed, planning_budget: 30, allocation_budget: 30, planning_work: 4}",
                             "{replan: all, planning_budget: 30, allocation_budget: 30, planning_work: 40}"})
    {
        const fleet::World w = smallWarehouse(3, yaml);
        const fleet::EpisodeResult a = runRecorded(w);
        const fleet::EpisodeResult b = runRecorded(w);
        int cut = 0;
        for (const fleet::ReplanEvent &e : a.replanEvents)
            cut += e.fallback.find("work budget") != std::string::npos ? 1 : 0;
        EXPECT_GT(cut, 0) << yaml;  // the work budget did fire
        EXPECT_EQ(a.metrics.budgetWallOverruns, 0) << yaml;
        ASSERT_EQ(a.replanEvents.size(), b.replanEvents.size()) << yaml;
        for (std::size_t k = 0; k < a.replanEvents.size(); ++k)
        {
            EXPECT_EQ(a.replanEvents[k].step, b.replanEvents[k].step) << yaml << " event " << k;
            EXPECT_EQ(a.replanEvents[k].fallback, b.replanEvents[k].fallback) << yaml << " event " << k;
            EXPECT_EQ(a.replanEvents[k].planner, b.replanEvents[k].planner) << yaml << " event " << k;
        }
        EXPECT_EQ(a.metrics.tasksCompleted, b.metrics.tasksCompleted) << yaml;
        EXPECT_EQ(a.metrics.totalUtility, b.metrics.totalUtility) << yaml;
        EXPECT_EQ(a.metrics.distance, b.metrics.distance) << yaml;
        EXPECT_EQ(a.metrics.steps, b.metrics.steps) << yaml;
        ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
        for (std::size_t i = 0; i < a.trajectories.size(); ++i)
        {
            ASSERT_EQ(a.trajectories[i].size(), b.trajectories[i].size()) << yaml << " robot " << i;
            for (std::size_t k = 0; k < a.trajectories[i].size(); ++k)
            {
                EXPECT_EQ(a.trajectories[i][k].x, b.trajectories[i][k].x) << yaml << " robot " << i << " step " << k;
                EXPECT_EQ(a.trajectories[i][k].y, b.trajectories[i][k].y) << yaml << " robot " << i << " step " << k;
            }
        }
    }
}

TEST(PartialReplan, PlanningWorkOutOfRangeIsAnError)
{
    fleet::World w = smallWarehouse(1, "{planning_work: -1}");
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    fleet::test::expectInputError([&] { policy.reset(w); }, {"policy.planning_work"});
}
