// How a robot executes a plan between cell centres: full speed along a straight run it joins slightly off the
// line, waiting at its cell's centre while its first gate is closed, and backing off from an obstacle corner.
// Noise-free, steering by the true pose, so every figure follows from the geometry given in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/Episode.h"
#include "core/Unicycle.h"
#include "tests/support/NarrowingLocalizer.h"

namespace
{
    /** Gives \e robot one fixed route to task 0 at the start; its first gate opens at \e gateOpensAt; \e guards:
        the separation guard is on. */
    class OneRoute : public fleet::Coordinator
    {
    public:
        OneRoute(std::vector<fleet::Vec2> waypoints, double gateOpensAt = 0.0, int robot = 0, bool guards = false)
            : waypoints_(std::move(waypoints)), gateOpensAt_(gateOpensAt), robot_(robot), guards_(guards)
        {
        }
        /** The plan's route cells (empty: a plan of waypoints alone). */
        void setCells(std::vector<fleet::Cell> cells)
        {
            cells_ = std::move(cells);
        }
        std::string name() const override
        {
            return "one-route";
        }
        void reset(const fleet::World &) override
        {
        }
        std::vector<std::optional<fleet::RobotPlan>> plan(const fleet::Snapshot &s) override
        {
            std::vector<std::optional<fleet::RobotPlan>> out(s.robots.size());
            if (s.reason == fleet::ReplanReason::Start)
            {
                fleet::RobotPlan p;
                p.task = 0;
                p.waypoints = waypoints_;
                p.cells = cells_;
                out[static_cast<std::size_t>(robot_)] = p;
            }
            return out;
        }
        bool mayProceed(int, std::size_t index, const fleet::Snapshot &s) override
        {
            return index > 0 || s.time >= gateOpensAt_;
        }
        bool guardsSeparation() const override
        {
            return guards_;
        }

    private:
        std::vector<fleet::Vec2> waypoints_;
        std::vector<fleet::Cell> cells_;
        double gateOpensAt_;
        int robot_;
        bool guards_;
    };

    /** A world on \e grid with one robot at \e start and one task on \e taskCell; no noise, the default
        controller (k_v 1, heading gate 0.1, straight-run speed), r_rob 0.4. */
    fleet::World world(fleet::OccupancyGrid grid, fleet::Pose start, fleet::Cell taskCell)
    {
        fleet::World w;
        w.grid = std::move(grid);
        w.planning = w.grid;
        w.travel = std::make_unique<fleet::TravelTimes>(w.planning, 1.0);
        w.scenario.dt = 0.1;
        w.scenario.maxSteps = 400;
        w.scenario.noise = {0.0, 0.0};
        w.starts = {start};
        w.tasks = {fleet::Task{0, taskCell, 0.0, 1000.0, 1.0, 10.0, 1.0}};
        return w;
    }

    /** A width x height grid whose free cells are those (x, y) for which \e free holds. */
    template <typename Free>
    fleet::OccupancyGrid gridWhere(int width, int height, Free free)
    {
        fleet::OccupancyGrid g(width, height);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                g.setBlocked(x, y, !free(x, y));
        return g;
    }

    /** A straight corridor along row 1 of a width x 3 grid. */
    fleet::OccupancyGrid corridor(int width)
    {
        fleet::OccupancyGrid g(width, 3);
        for (int x = 0; x < width; ++x)
        {
            g.setBlocked(x, 0, true);
            g.setBlocked(x, 2, true);
        }
        g.setBlocked(0, 1, true);
        g.setBlocked(width - 1, 1, true);
        return g;
    }
}  // namespace

TEST(Execution, StraightRunJoinedOffTheLineIsDrivenAtFullSpeed)
{
    // The robot starts 0.03 off the row's centre line. The run (2.5 .. 7.5, 1.5) is straight, so the speed comes
    // from the distance to its end: k_v * d >= 1 = v_max while d >= 1, i.e. until x = 6.5. Slowing down for the
    // first waypoint instead would command v = k_v * 0.5 = 0.5 at x = 2.0.
    const fleet::World w = world(corridor(9), {1.5, 1.53, 0.0}, {7, 1});
    OneRoute c({{2.5, 1.5}, {3.5, 1.5}, {4.5, 1.5}, {5.5, 1.5}, {6.5, 1.5}, {7.5, 1.5}});
    fleet::EpisodeOptions options;
    int checked = 0;
    double before = 1.5;  // x at the start of the step
    options.trace = [&](const fleet::TraceRow &row)
    {
        if (row.activity == fleet::RobotActivity::Moving && before < 6.4)
        {
            ++checked;
            EXPECT_GT(row.command.v, 0.99) << "step " << row.step << " at x = " << before;
        }
        before = row.truth.x;
    };
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_GT(checked, 40);  // 4.9 cells at 1 cell/s
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
    EXPECT_EQ(r.metrics.obstacleHits, 0);
}

TEST(Execution, RobotHeldAtItsFirstGateWaitsAtTheCentreOfItsCell)
{
    // The robot starts 0.3 past the centre of cell (1, 1), facing its first waypoint (2.5, 1.5), whose gate
    // opens at t = 6 s. It turns round (pi at 2 rad/s, about 1.6 s) and drives back to (1.5, 1.5) (0.3 cells),
    // where it holds until the gate opens; then it drives to the task.
    const fleet::World w = world(corridor(6), {1.8, 1.5, 0.0}, {4, 1});
    OneRoute c({{2.5, 1.5}, {3.5, 1.5}, {4.5, 1.5}}, 6.0);
    fleet::EpisodeOptions options;
    fleet::Pose at5s;
    options.trace = [&](const fleet::TraceRow &row)
    {
        if (row.step == 49)
            at5s = row.truth;
        if (row.time < 6.0 - 1e-9)
        {
            EXPECT_LT(row.truth.x, 1.8 + 1e-9) << "moved towards a closed gate at step " << row.step;
        }
    };
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_LT(std::hypot(at5s.x - 1.5, at5s.y - 1.5), 0.1);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
    EXPECT_EQ(r.metrics.obstacleHits, 0);
}

TEST(Execution, RobotPressedIntoAnObstacleCornerBacksOffAndArrives)
{
    // Free cells (6, 6), (7, 6), (8, 6) and (8, 7); cell (7, 7) is blocked. The robot is at (8.29, 6.71) in cell
    // (8, 6), 0.41 from the corner (8, 7) of the blocked cell (r_rob = 0.4), facing its waypoint (7.5, 6.5): the
    // straight line there brings the disc within 0.37 of that corner after one step of 0.1, so every step along
    // it is reverted. Backing off to (8.5, 6.5) first, the moves between cell centres are clear.
    fleet::OccupancyGrid g(10, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            g.setBlocked(x, y, true);
    for (const fleet::Cell c : {fleet::Cell{6, 6}, fleet::Cell{7, 6}, fleet::Cell{8, 6}, fleet::Cell{8, 7}})
        g.setBlocked(c.x, c.y, false);
    const double heading = std::atan2(6.5 - 6.71, 7.5 - 8.29);
    const fleet::World w = world(g, {8.29, 6.71, heading}, {6, 6});
    OneRoute c({{7.5, 6.5}, {6.5, 6.5}});
    fleet::EpisodeOptions options;
    int revertedRows = 0;  // the trace marks each reverted step, where the robot kept its position
    fleet::Pose last = w.starts[0];
    options.trace = [&](const fleet::TraceRow &row)
    {
        if (row.reverted)
        {
            ++revertedRows;
            EXPECT_NE(row.command.v, 0.0);
            EXPECT_EQ(row.truth.x, last.x);
            EXPECT_EQ(row.truth.y, last.y);
        }
        last = row.truth;
    };
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
    EXPECT_GT(r.metrics.obstacleHits, 0);  // it did bump into the corner ...
    EXPECT_LE(r.metrics.obstacleHits, 6);  // ... and backed off after 3 reverted steps
    EXPECT_EQ(revertedRows, r.metrics.obstacleHits);
}

namespace
{
    /** Robot 1 drives along row 2 from (1.5, 2.5) to (7.5, 2.5) with the separation guard; robot 0 has no plan. */
    OneRoute passParked()
    {
        std::vector<fleet::Vec2> route;
        for (int x = 2; x <= 7; ++x)
            route.push_back({x + 0.5, 2.5});
        return OneRoute(route, 0.0, 1, true);
    }

    /** A belief 2.5 standard deviations off the truth across the corridor, towards -y: its standard deviation
        grows by 0.002 per step of motion up to 0.12 and shrinks by 5 % per step at rest (fixes narrowing it), and
        the error shrinks with it, as an honest filter's would. */
    class BiasedLocalizer : public fleet::Localizer
    {
    public:
        explicit BiasedLocalizer(const fleet::Pose &start) : truth_(start)
        {
        }
        void step(int, const fleet::Pose &truePose, const fleet::Control &commanded, double, std::mt19937_64 &) override
        {
            truth_ = truePose;
            sigma_ = commanded.v != 0.0 ? std::min(0.12, sigma_ + 0.002) : 0.95 * sigma_;
        }
        fleet::Belief belief() const override
        {
            fleet::Belief b;
            b.mean = {truth_.x, truth_.y - 2.5 * sigma_, truth_.theta};
            b.covariance = Eigen::Vector3d(sigma_ * sigma_, sigma_ * sigma_, 1e-6).asDiagonal();
            return b;
        }

    private:
        fleet::Pose truth_;
        double sigma_{0.12};
    };

    /** Robot 1 in row 2 of a 12 x 5 room with free rows 1 to 3 (no wall beside its way, so the rule that keeps a
        robot still beside a shelf while its belief is wide across its way does not apply), robot 0 in cell (4, 3)
        (\e parked) or (10, 3). */
    fleet::World passingWorld(bool parked)
    {
        fleet::OccupancyGrid g(12, 5);
        for (int x = 0; x < 12; ++x)
        {
            g.setBlocked(x, 0, true);
            g.setBlocked(x, 4, true);
        }
        for (int y = 0; y < 5; ++y)
        {
            g.setBlocked(0, y, true);
            g.setBlocked(11, y, true);
        }
        fleet::World w = world(g, {1.5, 2.5, 0.0}, {7, 2});
        // Without a neighbour on the way, robot 0 waits in the far corner instead, out of reach.
        w.starts = {parked ? fleet::Pose{4.5, 3.5, 0.0} : fleet::Pose{10.5, 3.5, 0.0}, {1.5, 2.5, 0.0}};
        return w;
    }
}  // namespace

TEST(Execution, RobotPassingAParkedNeighbourWithABiasedBeliefKeepsDeltaMin)
{
    fleet::EpisodeOptions options;
    options.localizer = [](int robot, const fleet::Pose &start) -> std::unique_ptr<fleet::Localizer>
    {
        if (robot == 1)
            return std::make_unique<BiasedLocalizer>(start);
        return std::make_unique<fleet::TruthLocalizer>(start);
    };
    const auto closestTo = [](const std::vector<fleet::Pose> &path, fleet::Vec2 p)
    {
        double best = 1e9;
        for (const fleet::Pose &q : path)
            best = std::min(best, std::hypot(q.x - p.x, q.y - p.y));
        return best;
    };
    options.record = true;
    // The hazard: alone, the robot steers its belief along y = 2.5, so its body runs 2.5 x 0.12 = 0.3 to the
    // +y side and passes (4.5, 3.5) at about 0.7 < delta_min = 0.8.
    OneRoute alone = passParked();
    const auto free = fleet::runEpisode(passingWorld(false), alone, options);
    ASSERT_EQ(free.metrics.tasksCompleted, 1);
    EXPECT_LT(closestTo(free.trajectories[1], {4.5, 3.5}), 0.75);
    // With robot 0 parked there, the separation guard holds robot 1 until its belief has narrowed enough, and it
    // passes without a contact and still arrives.
    OneRoute beside = passParked();
    const auto r = fleet::runEpisode(passingWorld(true), beside, options);
    EXPECT_EQ(r.metrics.collisionEvents, 0);
    EXPECT_EQ(r.metrics.collisionSteps, 0);
    EXPECT_GE(closestTo(r.trajectories[1], {4.5, 3.5}), 0.8);
    EXPECT_GT(r.metrics.separationHolds, 0);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
    EXPECT_EQ(r.metrics.obstacleHits, 0);
}

TEST(Execution, ARobotHeldBesideANeighbourDoesNotCreepTowardsIt)
{
    // Robot 1's belief is 0.1 wide for good, so the guard holds it once a step would bring it within
    // delta_min + 4 x 0.1 = 1.2 of robot 0 (parked at (4.5, 3.5), a row beside its way), and it waits there to the
    // end. With actuation noise of 0.3 cells/s, a held robot that still turned on the spot drew that noise on its
    // speed too and walked towards its neighbour; standing still, it keeps the 1.2.
    fleet::World w = passingWorld(true);
    w.scenario.noise = {0.3, 0.03};
    w.scenario.maxSteps = 600;
    fleet::EpisodeOptions options;
    options.record = true;
    options.localizer = [](int robot, const fleet::Pose &start) -> std::unique_ptr<fleet::Localizer>
    {
        if (robot == 1)
            return std::make_unique<fleet::test::NarrowingLocalizer>(start, 0.1, 0.1, 0.0);  // 0.1 wide for good
        return std::make_unique<fleet::TruthLocalizer>(start);
    };
    OneRoute c = passParked();
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_GT(r.metrics.separationHolds, 300);
    EXPECT_EQ(r.metrics.collisionEvents, 0);
    double closest = 1e9;
    for (const fleet::Pose &q : r.trajectories[1])
        closest = std::min(closest, std::hypot(q.x - 4.5, q.y - 3.5));
    EXPECT_GE(closest, 1.1);
}

namespace
{
    /** A belief (dx, dy) off \e truth with the true heading, 0.01 cells wide. */
    fleet::Belief sharpBelief(const fleet::Pose &truth, double dx, double dy)
    {
        fleet::Belief b;
        b.mean = {truth.x + dx, truth.y + dy, truth.theta};
        b.covariance = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
        return b;
    }

    /** A belief 0.15 cells ahead of the truth along +x while the robot drives, 0.06 ahead from the first step it
        stands still on (a scan corrects most of the error in the direction the LiDAR constrained least), 0.01
        wide. */
    class AheadUntilStoppedLocalizer : public fleet::Localizer
    {
    public:
        explicit AheadUntilStoppedLocalizer(const fleet::Pose &start) : truth_(start)
        {
        }
        void step(int, const fleet::Pose &truePose, const fleet::Control &commanded, double, std::mt19937_64 &) override
        {
            truth_ = truePose;
            if (commanded.v > 0.0 && ahead_ >= 0.0)
                ahead_ = 0.15;
            else if (ahead_ > 0.0)
                ahead_ = -1.0;  // corrected, for good
        }
        fleet::Belief belief() const override
        {
            return sharpBelief(truth_, ahead_ < 0.0 ? 0.06 : ahead_, 0.0);
        }

    private:
        fleet::Pose truth_;
        double ahead_{0.0};  // -1: corrected
    };
}  // namespace

TEST(Execution, ARobotThatTurnedOffTheCellCentreReturnsToItBeforeEnteringAnAisle)
{
    // Row 5 is free from x = 1 to 4; from cell (4, 5) a one-cell aisle runs down to (4, 2) between shelves at
    // x = 3 and x = 5, whose clearance is 0.5 - 0.4 = 0.1. Driving +x with its belief 0.15 ahead, the robot reaches
    // the turning waypoint (4.5, 5.5) within 0.1 by its belief, 0.1 off the aisle's centre line x = 4.5, more than
    // the 0.1 - 4 x 0.01 = 0.06 its belief's spread allows: it goes on to the centre by its belief (return 1) and
    // stands still 0.15 short of it in truth. There its belief falls back to 0.06 ahead, 0.09 off the line, so it
    // returns again (return 2) and enters the aisle 0.06 plus the line tracking's offset off the line, inside the
    // clearance. Without the returns it turns 0.25 short in truth and, tracking the line by a belief 0.06 off, hits
    // the shelf at x = 4 (3 reverted steps).
    const fleet::World w = world(
        gridWhere(7, 8, [](int x, int y) { return (y == 5 && x >= 1 && x <= 4) || (x == 4 && y >= 2 && y <= 4); }),
        {1.5, 5.5, 0.0}, {4, 2});
    OneRoute c({{2.5, 5.5}, {3.5, 5.5}, {4.5, 5.5}, {4.5, 4.5}, {4.5, 3.5}, {4.5, 2.5}});
    fleet::EpisodeOptions options;
    options.localizer = [](int, const fleet::Pose &start) -> std::unique_ptr<fleet::Localizer>
    { return std::make_unique<AheadUntilStoppedLocalizer>(start); };
    std::optional<double> stoppedAt;  // true x where the robot first stood still
    double worstInAisle = 0.0;
    options.trace = [&](const fleet::TraceRow &row)
    {
        if (!stoppedAt && row.step > 0 && row.command.v == 0.0)
            stoppedAt = row.truth.x;
        if (row.truth.y < 5.0)
            worstInAisle = std::max(worstInAisle, std::abs(row.truth.x - 4.5));
    };
    const auto r = fleet::runEpisode(w, c, options);
    ASSERT_TRUE(stoppedAt.has_value());
    EXPECT_NEAR(*stoppedAt, 4.35, 0.02);
    EXPECT_EQ(r.metrics.recentres, 2);
    EXPECT_LT(worstInAisle, 0.1);
    EXPECT_EQ(r.metrics.obstacleHits, 0);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
}

TEST(Execution, ARobotThatStoppedOffItsCellCentreSetsOutOnANewPlanFromTheCentre)
{
    // A robot came up the aisle at x = 2 and stopped in cell (2, 1), 0.24 past its centre, when its task expired.
    // Its new route runs east along row 1 from that cell, under the shelf row y = 2 that starts at x = 3, and its
    // waypoints begin at the next cell (3.5, 1.5). Driving from where it stands straight to that waypoint, its body
    // (radius 0.4) would pass the shelf corner (3, 2) at 0.37. It first returns to the centre of its cell, the start of
    // the route's line, and then drives along the row without touching the shelf.
    const fleet::World w =
        world(gridWhere(8, 4, [](int x, int y) { return (y == 1 && x >= 1 && x <= 6) || (x == 2 && y == 2); }),
              {2.5, 1.74, M_PI / 2}, {5, 1});
    OneRoute c({{3.5, 1.5}, {4.5, 1.5}, {5.5, 1.5}});
    c.setCells({{2, 1}, {3, 1}, {4, 1}, {5, 1}});
    double worstUnderShelf = 0.0;
    fleet::EpisodeOptions options;
    options.trace = [&](const fleet::TraceRow &row)
    {
        if (row.truth.x > 2.6)
            worstUnderShelf = std::max(worstUnderShelf, row.truth.y - 1.5);
    };
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_EQ(r.metrics.recentres, 1);
    EXPECT_LT(worstUnderShelf, 0.1);
    EXPECT_EQ(r.metrics.obstacleHits, 0);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
}

namespace
{
    /** The truth as the belief, 0.01 wide, until the robot passes x = 3.6; from there on 0.06 off it towards +y (a
        fix that moved the mean across the way). */
    class JumpAcrossLocalizer : public fleet::Localizer
    {
    public:
        explicit JumpAcrossLocalizer(const fleet::Pose &start) : truth_(start)
        {
        }
        void step(int, const fleet::Pose &truePose, const fleet::Control &, double, std::mt19937_64 &) override
        {
            truth_ = truePose;
            jumped_ = jumped_ || truth_.x > 3.6;
        }
        fleet::Belief belief() const override
        {
            return sharpBelief(truth_, 0.0, jumped_ ? 0.06 : 0.0);
        }

    private:
        fleet::Pose truth_;
        bool jumped_{false};
    };
}  // namespace

TEST(Execution, ARobotUnderWayTracksItsLineInsteadOfReturningToTheCellItIsIn)
{
    // In the corridor of row 1 (walls on both sides), the robot passes waypoint (3.5, 1.5) on its line, and at
    // x = 3.6, 0.1 into the cell of that waypoint, its belief jumps 0.06 across the way. It is under way, facing
    // along its run: it tracks the line on instead of turning back towards the centre of the cell it is in, which
    // would take it towards a robot that follows it into the cell it left.
    const fleet::World w = world(corridor(9), {1.5, 1.5, 0.0}, {7, 1});
    OneRoute c({{2.5, 1.5}, {3.5, 1.5}, {4.5, 1.5}, {5.5, 1.5}, {6.5, 1.5}, {7.5, 1.5}});
    fleet::EpisodeOptions options;
    options.localizer = [](int, const fleet::Pose &start) -> std::unique_ptr<fleet::Localizer>
    { return std::make_unique<JumpAcrossLocalizer>(start); };
    double furthest = 1.5, worstHeading = 0.0;
    options.trace = [&](const fleet::TraceRow &row)
    {
        EXPECT_GT(row.truth.x, furthest - 1e-9) << "drove back at step " << row.step;
        furthest = std::max(furthest, row.truth.x);
        worstHeading = std::max(worstHeading, std::abs(row.truth.theta));
    };
    const auto r = fleet::runEpisode(w, c, options);
    EXPECT_EQ(r.metrics.recentres, 0);
    EXPECT_LT(worstHeading, 0.5);  // it never turned across its way
    EXPECT_EQ(r.metrics.obstacleHits, 0);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);
}
