// The coordinated policy: its plans, fallbacks and travel-time model, and execution through the action
// dependency graph (a robot between two cells at a replan is planned from the cell it enters).
#include <gtest/gtest.h>

#include <cstdlib>

#include "allocation/policies/CoordinatedPolicy.h"
#include "core/Episode.h"
#include "core/Scenario.h"
#include "estimation/EkfLocalizer.h"
#include "planners/mapf/JointSolution.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/spaces/JointGridStateSpace.h"
#include "tests/support/TestData.h"

namespace
{
    namespace ob = ompl::base;

    /** A joint planner that ends with a fixed status; with EXACT_SOLUTION it adds a plan that keeps every robot on
        its start cell (which reaches no goal). */
    class FixedStatusPlanner : public ob::Planner
    {
    public:
        FixedStatusPlanner(const ob::SpaceInformationPtr &si, ob::PlannerStatus::StatusType status)
            : ob::Planner(si, "FixedStatus"), status_(status)
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
        {
            if (status_ == ob::PlannerStatus::EXACT_SOLUTION)
            {
                const auto &space = fleet::planners::jointSpaceOf(si_, getName());
                std::vector<std::vector<fleet::Cell>> stay;
                for (const fleet::Cell &c : space.cells(pdef_->getStartState(0)))
                    stay.push_back({c});
                fleet::planners::addJointSolution(si_, pdef_, stay, getName());
            }
            return status_;
        }

    private:
        ob::PlannerStatus::StatusType status_;
    };

    void registerFixedStatusPlanners()
    {
        auto add = [](const char *name, ob::PlannerStatus::StatusType status)
        {
            fleet::planners::PlannerRegistry::instance().add(
                {name, "test planner", fleet::planners::PlannerSpace::Joint, false,
                 [status](const ob::SpaceInformationPtr &si) -> ob::PlannerPtr
                 { return std::make_shared<FixedStatusPlanner>(si, status); }});
        };
        add("TestTimesOut", ob::PlannerStatus::TIMEOUT);
        add("TestAborts", ob::PlannerStatus::ABORT);
        add("TestStaysPut", ob::PlannerStatus::EXACT_SOLUTION);
    }
    /** Corridor y = 1 (x = 1..5) with a one-cell pocket (3, 2) above the middle. Robot 0 starts at (1, 1) and
        serves a task at (5, 1); robot 1 starts in the pocket and serves a task there released at t = 100. */
    fleet::World pocketWorld()
    {
        fleet::World w;
        w.grid = fleet::OccupancyGrid(7, 4);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 7; ++x)
                w.grid.setBlocked(x, y, !(y == 1 && x >= 1 && x <= 5) && !(x == 3 && y == 2));
        w.planning = w.grid;
        w.travel = std::make_unique<fleet::TravelTimes>(w.planning, 1.0);
        w.starts = {{1.5, 1.5, 0.0}, {3.5, 2.5, 0.0}};
        w.tasks = {fleet::Task{0, {5, 1}, 0.0, 1000.0, 1.0, 10.0, 1.0},
                   fleet::Task{1, {3, 2}, 100.0, 1000.0, 1.0, 10.0, 1.0}};
        return w;
    }

    fleet::Snapshot snapshotAt(const fleet::World &w, const std::vector<fleet::Vec2> &beliefs)
    {
        fleet::Snapshot s;
        s.tasks = {fleet::TaskStatus::Open, fleet::TaskStatus::Open};
        s.holder = {-1, -1};
        for (std::size_t i = 0; i < beliefs.size(); ++i)
        {
            fleet::RobotView v;
            v.belief.mean << beliefs[i].x, beliefs[i].y, w.starts[i].theta;
            v.belief.covariance = Eigen::Matrix3d::Identity() * 1e-4;
            s.robots.push_back(v);
        }
        return s;
    }
}  // namespace

TEST(CoordinatedPolicy, TravelUncertaintyComesFromThePolicySection)
{
    fleet::World w = pocketWorld();
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    policy.reset(w);
    ASSERT_EQ(policy.travelModel().outcomes().size(), 3u);  // the late-leg default: 1, 1.3, 1.7
    EXPECT_DOUBLE_EQ(policy.travelModel().outcomes()[2].scale, 1.7);

    w.scenario.source = "s.yaml";
    w.scenario.policy = YAML::Load("travel_uncertainty: {model: deterministic}");
    policy.reset(w);
    EXPECT_TRUE(policy.travelModel().isDeterministic());

    w.scenario.policy = YAML::Load(
        "travel_uncertainty:\n  model: discrete\n  outcomes:\n"
        "    - {probability: 0.5, scale: 1.0}\n    - {probability: 0.5, scale: 2.0}\n");
    policy.reset(w);
    ASSERT_EQ(policy.travelModel().outcomes().size(), 2u);
    EXPECT_DOUBLE_EQ(policy.travelModel().outcomes()[1].scale, 2.0);

    w.scenario.policy = YAML::Load(
        "travel_uncertainty:\n  model: discrete\n  outcomes:\n"
        "    - {probability: 0.5, scale: 1.0}\n    - {probability: 0.4, scale: 2.0}\n");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"s.yaml:4", "policy.travel_uncertainty"});
    w.scenario.policy = YAML::Load("travel_uncertainty: {model: lognormal}");
    fleet::test::expectInputError([&] { policy.reset(w); }, {"s.yaml:1", "policy.travel_uncertainty.model"});
}

TEST(CoordinatedPolicy, NamesThePlannerThatPlannedAndPlansThroughTheRegistry)
{
    const fleet::World w = pocketWorld();
    for (const char *planner : {"PMCBS", "CBS", "ECBS", "PrioritizedPlanning"})
    {
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {planner, {}});
        policy.reset(w);
        const auto plans = policy.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
        ASSERT_TRUE(plans[0].has_value()) << planner;
        EXPECT_EQ(plans[0]->cells.back(), (fleet::Cell{5, 1})) << planner;
        EXPECT_EQ(policy.lastPlanSource().planner, planner);
        EXPECT_EQ(policy.lastPlanSource().fallback, "") << planner;
        EXPECT_EQ(policy.fallbacks(), 0) << planner;
    }
}

TEST(CoordinatedPolicy, RegionPlanAndGraphComeFromThePmcbsPlanner)
{
    const fleet::World w = pocketWorld();
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    policy.reset(w);
    const fleet::planners::RegionGraph *before = policy.regionGraph();
    policy.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
    const fleet::planners::RegionGraph *graph = policy.regionGraph();
    ASSERT_NE(graph, nullptr);
    EXPECT_NE(graph, before);  // the planner's graph, not the parking rule's segmentation
    // Robot 0's region path runs from the region of (1, 1) to the region of (5, 1) through adjacent regions.
    ASSERT_EQ(policy.regionPaths()[0].size(), 1u);
    const auto &path = policy.regionPaths()[0][0];
    EXPECT_EQ(path.front(), graph->regionOf({1, 1}));
    EXPECT_EQ(path.back(), graph->regionOf({5, 1}));
    for (std::size_t k = 1; k < path.size(); ++k)
        EXPECT_NE(graph->edge(path[k - 1], path[k]), nullptr);
}

TEST(CoordinatedPolicy, InvalidInstanceFallsBackToGridAStarAndSaysWhy)
{
    // Two beliefs in one cell: no joint plan exists; each robot follows its own GridAStar path.
    const fleet::World w = pocketWorld();
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    policy.reset(w);
    const auto plans = policy.plan(snapshotAt(w, {{1.5, 1.5}, {1.6, 1.4}}));
    EXPECT_EQ(policy.lastPlanSource().planner, "GridAStar");
    EXPECT_EQ(policy.lastPlanSource().fallback.rfind("invalid instance: ", 0), 0u) << policy.lastPlanSource().fallback;
    EXPECT_EQ(policy.fallbacks(), 1);
    // Each fallback route is a shortest 4-connected path from (1, 1) to the robot's goal, without repeats.
    for (const auto &plan : plans)
    {
        ASSERT_TRUE(plan.has_value());
        ASSERT_FALSE(plan->cells.empty());
        EXPECT_EQ(plan->cells.front(), (fleet::Cell{1, 1}));
        EXPECT_EQ(static_cast<int>(plan->cells.size()) - 1, w.travel->steps({1, 1}, plan->cells.back()));
        for (std::size_t k = 1; k < plan->cells.size(); ++k)
            EXPECT_EQ(
                std::abs(plan->cells[k].x - plan->cells[k - 1].x) + std::abs(plan->cells[k].y - plan->cells[k - 1].y),
                1);
    }
    // The next plan, from distinct cells, is PM-CBS's again.
    policy.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
    EXPECT_EQ(policy.lastPlanSource().planner, "PMCBS");
    EXPECT_EQ(policy.lastPlanSource().fallback, "");
}

TEST(CoordinatedPolicy, PlannerNamesAndParametersAreChecked)
{
    fleet::test::expectInputError(
        [] {
            fleet::CoordinatedPolicy("scoba-cbs", {"scoba", {}}, {"Nonexistent", {}});
        },
        {"--planner", "Nonexistent", "joint planners: CBS, ECBS, LNS, LaCAM, PMCBS, PrioritizedPlanning"});
    fleet::test::expectInputError(
        [] {
            fleet::CoordinatedPolicy("scoba-cbs", {"scoba", {}}, {"GridAStar", {}});
        },
        {"--planner", "single-agent", "joint planner (CBS, ECBS, LNS, LaCAM, PMCBS, PrioritizedPlanning)"});
    const fleet::World w = pocketWorld();
    fleet::CoordinatedPolicy ecbs("scoba-cbs", {"scoba", {}}, {"ECBS", {}});
    ecbs.setPlannerParams({{"w", "1.5"}});
    ecbs.reset(w);
    ecbs.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
    EXPECT_EQ(ecbs.lastPlanSource().planner, "ECBS");
    ecbs.setPlannerParams({{"focal_weight", "1.5"}});
    fleet::test::expectInputError([&] { ecbs.reset(w); }, {"--param", "focal_weight", "w"});
    ecbs.setPlannerParams({{"w", "0.5"}});
    fleet::test::expectInputError([&] { ecbs.reset(w); }, {"--param w"});
}

TEST(CoordinatedPolicy, PlannerTimeoutFailureAndInvalidPlansFallBackToGridAStarAndSayWhy)
{
    registerFixedStatusPlanners();
    const fleet::World w = pocketWorld();
    const std::vector<std::pair<const char *, const char *>> cases = {{"TestTimesOut", "planner timeout (0.5 s)"},
                                                                      {"TestAborts", "planner failure: ABORT"},
                                                                      {"TestStaysPut", "invalid plan: "}};
    for (const auto &c : cases)
    {
        fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {c.first, {}});
        policy.reset(w);
        const auto plans = policy.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
        EXPECT_EQ(policy.lastPlanSource().planner, "GridAStar") << c.first;
        EXPECT_EQ(policy.lastPlanSource().fallback.rfind(c.second, 0), 0u) << policy.lastPlanSource().fallback;
        EXPECT_EQ(policy.fallbacks(), 1) << c.first;
        ASSERT_TRUE(plans[0].has_value());
        EXPECT_EQ(plans[0]->cells.back(), (fleet::Cell{5, 1})) << c.first;  // robot 0's own GridAStar path
        EXPECT_EQ(plans[0]->cells.size(), 5u) << c.first;
    }
}

TEST(CoordinatedPolicy, RobotBetweenTwoCellsIsPlannedFromTheCellItEnters)
{
    const fleet::World w = pocketWorld();
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    policy.reset(w);
    const auto first = policy.plan(snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}}));
    ASSERT_TRUE(first[0].has_value());
    ASSERT_GE(first[0]->cells.size(), 3u);
    EXPECT_EQ(first[0]->cells[0], (fleet::Cell{1, 1}));
    EXPECT_EQ(first[0]->cells[1], (fleet::Cell{2, 1}));
    EXPECT_EQ(first[0]->cells.size(), first[0]->times.size());
    EXPECT_DOUBLE_EQ(first[0]->waypoints[0].x, 1.5);  // first the centre of the cell it is in
    const auto snap = snapshotAt(w, {{1.5, 1.5}, {3.5, 2.5}});
    EXPECT_TRUE(policy.mayProceed(0, 0, snap));
    EXPECT_TRUE(policy.mayProceed(0, 1, snap));  // the move (1, 1) -> (2, 1) starts
    EXPECT_TRUE(policy.dependencyGraph().inFlight(0));

    // A replan while robot 0 is between (1, 1) and (2, 1): the move under way stays.
    const auto again = policy.plan(snapshotAt(w, {{1.9, 1.5}, {3.5, 2.5}}));
    ASSERT_TRUE(again[0].has_value());
    ASSERT_GE(again[0]->cells.size(), 2u);
    EXPECT_EQ(again[0]->cells[0], (fleet::Cell{1, 1}));  // the cell it leaves, held until it arrives
    EXPECT_EQ(again[0]->cells[1], (fleet::Cell{2, 1}));
    EXPECT_DOUBLE_EQ(again[0]->waypoints[0].x, 2.5);
    EXPECT_TRUE(policy.dependencyGraph().inFlight(0));
    EXPECT_TRUE(policy.mayProceed(0, 0, snap));
    policy.reached(0, 0);
    EXPECT_FALSE(policy.dependencyGraph().inFlight(0));
    EXPECT_EQ(policy.offPlanStarts(), 0);

    // A belief two cells away from the committed cell: planned from the belief's cell, and counted.
    const auto off = policy.plan(snapshotAt(w, {{4.5, 1.5}, {3.5, 2.5}}));
    ASSERT_TRUE(off[0].has_value());
    EXPECT_EQ(off[0]->cells[0], (fleet::Cell{4, 1}));
    EXPECT_EQ(policy.offPlanStarts(), 1);
}

TEST(CoordinatedPolicy, ParkedRobotsHoldTheirCellsToTheEpisodesEndSoPlansFitTheSpacesHorizon)
{
    // In the 16 x 10 room a parked robot's region blocks robots bound through it. A parked robot used to hold its
    // cell for 100000 steps; PM-CBS then sent the robots that need its region through after that hold, past the
    // joint space's horizon of 4096 steps, and the event fell back to independent paths (7 times on this seed).
    // The hold now ends with the episode.
    const fleet::Scenario sc =
        fleet::loadScenario(fleet::test::sourcePath("data/scenarios/warehouse-room-metric.yaml"));
    const fleet::World w = fleet::buildWorld(sc, 4);
    fleet::CoordinatedPolicy policy("scoba-cbs", {"scoba", {}}, {"PMCBS", {}});
    fleet::EpisodeOptions options;
    options.localizer = fleet::estimation::scenarioLocalizerFactory(w);
    const fleet::EpisodeResult r = fleet::runEpisode(w, policy, options);
    ASSERT_GT(r.replanEvents.size(), 5u);
    for (const fleet::ReplanEvent &e : r.replanEvents)
        EXPECT_EQ(e.fallback.find("horizon"), std::string::npos) << "step " << e.step << ": " << e.fallback;
    EXPECT_EQ(r.metrics.collisionEvents, 0);
    EXPECT_GT(r.metrics.tasksCompleted, 0);
}
