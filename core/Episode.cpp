#include "core/Episode.h"

#include <algorithm>
#include <Eigen/Cholesky>
#include <chrono>
#include <limits>
#include <optional>
#include <cmath>
#include <stdexcept>

#include "core/CollisionWorld.h"
#include "core/Error.h"
#include "core/Random.h"
#include "core/Unicycle.h"

namespace fleet
{
    const char *toString(TaskStatus s)
    {
        switch (s)
        {
            case TaskStatus::Hidden:
                return "hidden";
            case TaskStatus::Open:
                return "open";
            case TaskStatus::Held:
                return "held";
            case TaskStatus::InService:
                return "in_service";
            case TaskStatus::Succeeded:
                return "succeeded";
            case TaskStatus::Failed:
                return "failed";
            case TaskStatus::Expired:
                return "expired";
        }
        return "?";
    }

    const char *toString(RobotActivity a)
    {
        switch (a)
        {
            case RobotActivity::Idle:
                return "idle";
            case RobotActivity::Moving:
                return "moving";
            case RobotActivity::Waiting:
                return "waiting";
            case RobotActivity::Serving:
                return "serving";
        }
        return "?";
    }

    namespace
    {
        double distanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
        {
            const double dx = b.x - a.x, dy = b.y - a.y;
            const double len2 = dx * dx + dy * dy;
            const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
            return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
        }

        struct RobotState
        {
            Pose truth;
            std::unique_ptr<Localizer> localizer;
            RobotView view;
            RobotPlan plan;
            Vec2 segmentStart;           // where the robot was when it turned towards the current waypoint
            bool startsAtCentre{false};  // segmentStart is a cell centre of the plan, not the belief at plan time
            double gateWait{0.0};
            bool gateReported{false};
            bool deviationReported{false};
            double settledAt{0.0};        // the belief is trusted for steering from this time on
            long reported{-1};            // the last waypoint whose arrival was reported to the coordinator
            int blockedSteps{0};          // consecutive steps whose translation was reverted
            std::optional<Vec2> backOff;  // cell centre the robot retreats to after bumping into an obstacle
            bool recentring{false};       // returning to the line of its segment before it passes a shelf
            bool translated{false};       // the last step's command translated
        };

        /** Nearest-rank percentile: the index of the ceil(q n)-th smallest of \e n sorted values. */
        std::size_t percentileRank(std::size_t n, double q)
        {
            const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n) - 1e-9));
            return std::clamp<std::size_t>(rank, 1, n) - 1;
        }

        /** Reverted steps in a row after which a robot backs off to the centre of its cell. */
        constexpr int kBumpSteps = 3;

        /** The state of one episode and the rules of §III-F/J that advance it. */
        class EpisodeRun
        {
        public:
            EpisodeRun(const World &world, Coordinator &coordinator, const EpisodeOptions &options)
                : world_(world)
                , sc_(world.scenario)
                , coordinator_(coordinator)
                , options_(options)
                , collisions_(world.grid, world.scenario.limits)
                , actuationRng_(makeRng(world.seed, RandomStream::Actuation))
                , sensorRng_(makeRng(world.seed, RandomStream::Sensors))
            {
                const int n = world.robotCount();
                robots_.resize(static_cast<std::size_t>(n));
                for (int i = 0; i < n; ++i)
                {
                    RobotState &r = robots_[static_cast<std::size_t>(i)];
                    r.truth = world.starts[static_cast<std::size_t>(i)];
                    r.localizer =
                        options.localizer ? options.localizer(i, r.truth) : std::make_unique<TruthLocalizer>(r.truth);
                    r.view.belief = r.localizer->belief();
                    spread_.push_back(positionSpread(r.view.belief));
                }
                tasks_.assign(world.tasks.size(), sc_.revealAtRelease ? TaskStatus::Hidden : TaskStatus::Open);
                holder_.assign(world.tasks.size(), -1);
                released_.assign(world.tasks.size(), false);
                result_.servedBy.assign(world.tasks.size(), -1);
                inContact_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), false);
                if (options.record)
                {
                    result_.trajectories.resize(static_cast<std::size_t>(n));
                    result_.plans.resize(static_cast<std::size_t>(n));
                    result_.planSteps.resize(static_cast<std::size_t>(n));
                }
            }

            EpisodeResult run()
            {
                const auto begin = std::chrono::steady_clock::now();
                coordinator_.reset(world_);
                guards_ = coordinator_.guardsSeparation();
                requestReplan(ReplanReason::Start);
                int step = 0;
                // A task stream runs for its whole horizon: more tasks may arrive after all known ones are resolved.
                for (; step < sc_.maxSteps && (sc_.stream.enabled || !allResolved()); ++step)
                {
                    const double t = step * sc_.dt;
                    updateTasks(step, t);
                    if (pending_)
                        replan(step, t);
                    for (std::size_t i = 0; i < robots_.size(); ++i)
                        advanceRobot(static_cast<int>(i), step, t);
                    countSeparations();
                    if (allResolved() && result_.metrics.finishStep < 0)
                        result_.metrics.finishStep = step + 1;
                }
                finish(step);
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                result_.metrics.realtimeFactor = wall > 0 ? step * sc_.dt / wall : 0.0;
                return std::move(result_);
            }

        private:
            bool allResolved() const
            {
                return std::all_of(tasks_.begin(), tasks_.end(), [](TaskStatus s) { return resolved(s); });
            }

            void requestReplan(ReplanReason reason)
            {
                if (!pending_ || static_cast<int>(reason) < static_cast<int>(reason_))
                    reason_ = reason;
                pending_ = true;
            }

            void resolveTask(int j, TaskStatus status)
            {
                const auto ju = static_cast<std::size_t>(j);
                tasks_[ju] = status;
                if (status == TaskStatus::Expired)
                    ++result_.metrics.deadlineMisses;
                const int r = holder_[ju];
                if (r >= 0)
                {
                    RobotState &rs = robots_[static_cast<std::size_t>(r)];
                    rs.view.task = -1;
                    rs.view.activity = RobotActivity::Idle;
                    rs.plan = RobotPlan{};
                }
                holder_[ju] = -1;
                if (world_.revealPool > 0)
                    --revealedOpen_;
                requestReplan(ReplanReason::TaskResolved);
            }

            /** The pool rule of a League of Robot Runners problem: the next hidden tasks, in order, become open
                until revealPool tasks are revealed and unresolved. */
            void revealFromPool(int step)
            {
                while (revealedOpen_ < world_.revealPool && nextReveal_ < tasks_.size())
                {
                    released_[nextReveal_] = true;
                    tasks_[nextReveal_++] = TaskStatus::Open;
                    ++revealedOpen_;
                    if (step > 0)
                        requestReplan(ReplanReason::TaskReleased);
                }
            }

            /** Releases, reveals and expiries at time t. */
            void updateTasks(int step, double t)
            {
                for (std::size_t j = 0; j < tasks_.size(); ++j)
                {
                    const Task &task = world_.tasks[j];
                    if (world_.revealPool == 0 && !released_[j] && t >= task.release)
                    {
                        released_[j] = true;
                        if (tasks_[j] == TaskStatus::Hidden)
                            tasks_[j] = TaskStatus::Open;
                        if (step > 0)
                            requestReplan(ReplanReason::TaskReleased);
                    }
                    const bool pending = tasks_[j] == TaskStatus::Hidden || tasks_[j] == TaskStatus::Open ||
                                         tasks_[j] == TaskStatus::Held;
                    if (pending && released_[j] == false && world_.revealPool > 0)
                        continue;  // hidden in the pool: its window starts when it is revealed
                    if (pending && t + task.duration > task.deadline + 1e-9)
                        resolveTask(static_cast<int>(j), TaskStatus::Expired);
                }
                if (world_.revealPool > 0)
                    revealFromPool(step);
            }

            Snapshot snapshot(int step, double t, ReplanReason reason) const
            {
                Snapshot s;
                s.step = step;
                s.time = t;
                s.reason = reason;
                for (const RobotState &r : robots_)
                    s.robots.push_back(r.view);
                s.tasks = tasks_;
                s.holder = holder_;
                return s;
            }

            void replan(int step, double t)
            {
                pending_ = false;
                const Snapshot snap = snapshot(step, t, reason_);
                const auto begin = std::chrono::steady_clock::now();
                auto plans = coordinator_.plan(snap);
                const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                result_.metrics.planningTime += seconds;
                const PlanSource source = coordinator_.lastPlanSource();
                result_.replanEvents.push_back({step, reason_, seconds, source.planner, source.fallback});
                ++result_.metrics.replans;
                if (!source.fallback.empty())
                    ++result_.metrics.plannerFallbacks;
                if (source.unfinished)
                    requestReplan(ReplanReason::Unfinished);
                if (source.wallClockStop)
                    ++result_.metrics.budgetWallOverruns;
                if (source.allocationCut)
                    ++result_.metrics.allocationBudgetCuts;
                if (plans.size() != robots_.size())
                    throw std::logic_error(coordinator_.name() + ": plan() must return one entry per robot");
                for (std::size_t i = 0; i < plans.size(); ++i)
                    if (plans[i])
                        applyPlan(static_cast<int>(i), std::move(*plans[i]));
            }

            void applyPlan(int i, RobotPlan plan)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                if (r.view.activity == RobotActivity::Serving)
                    return;  // a robot in service finishes it first
                const int old = r.view.task;
                if (plan.task != old)
                {
                    if (plan.task >= 0)
                    {
                        const auto ju = static_cast<std::size_t>(plan.task);
                        if (ju >= tasks_.size() || tasks_[ju] != TaskStatus::Open)
                            throw std::logic_error(coordinator_.name() + ": robot " + std::to_string(i) +
                                                   " claimed task " + std::to_string(plan.task) + " that is not open");
                        tasks_[ju] = TaskStatus::Held;
                        holder_[ju] = i;
                    }
                    if (old >= 0)
                    {
                        tasks_[static_cast<std::size_t>(old)] = TaskStatus::Open;
                        holder_[static_cast<std::size_t>(old)] = -1;
                    }
                    r.view.task = plan.task;
                }
                r.plan = std::move(plan);
                r.view.waypoint = 0;
                r.view.activity =
                    r.plan.waypoints.empty() && r.view.task < 0 ? RobotActivity::Idle : RobotActivity::Moving;
                startFirstSegment(r);
                r.deviationReported = false;
                r.reported = -1;
                r.gateReported = false;
                r.gateWait = 0.0;
                if (options_.record)
                {
                    result_.plans[static_cast<std::size_t>(i)].push_back(r.plan);
                    result_.planSteps[static_cast<std::size_t>(i)].push_back(result_.replanEvents.back().step);
                }
            }

            /** The robot's control for this step, and the task logic that goes with it. */
            Control decide(int i, int step, double t)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                const Pose belief = r.view.belief.pose();
                if (r.view.activity == RobotActivity::Serving)
                {
                    if (t + 1e-9 >= r.view.busyUntil)
                        completeService(i);
                    return {};
                }
                if (r.view.activity == RobotActivity::Idle)
                    return {};
                // An uncertain belief: keep still (waypoints count as reached only when it is trusted again).
                if (!steadyEnough(r, belief))
                    r.settledAt = t + kSteeringSettleTime;
                if (t < r.settledAt)
                    return {};
                auto &wps = r.plan.waypoints;
                // Skip waypoints already reached (all but the last), keeping the execution gates.
                while (r.view.waypoint < wps.size() &&
                       std::hypot(wps[r.view.waypoint].x - belief.x, wps[r.view.waypoint].y - belief.y) <
                           sc_.controller.waypointTolerance)
                {
                    if (r.reported != static_cast<long>(r.view.waypoint))
                    {
                        r.reported = static_cast<long>(r.view.waypoint);
                        coordinator_.reached(i, r.view.waypoint);
                    }
                    if (r.view.waypoint + 1 >= wps.size())
                        break;
                    if (!gateOpen(i, r.view.waypoint + 1, step, t))
                        return {};
                    startSegment(r, wps[r.view.waypoint], true);
                    ++r.view.waypoint;
                }
                if (wps.empty() || atEnd(r, belief))
                    return arrive(i, t);
                if (r.view.waypoint == 0 && !gateOpen(i, 0, step, t))
                    return holdInStartCell(r, belief);
                r.view.activity = RobotActivity::Moving;
                if (const auto c = backOff(i, belief))
                    return *c;
                if (const auto c = recentre(r, belief))
                    return *c;
                checkDeviation(r, belief);
                const Vec2 speedTarget =
                    sc_.controller.straightRunSpeed ? wps[straightRunEnd(r)] : wps[r.view.waypoint];
                const Vec2 aim = lineAim(r.segmentStart, wps[r.view.waypoint], belief, sc_.controller.lineLookahead);
                return steerTowards(belief, aim, speedTarget, sc_.controller, sc_.limits);
            }

            /** May the robot translate by its belief? Not while its position's standard deviation exceeds
                kMaxSteeringStd in some direction, nor, where a shelf (or the map's edge) is beside the segment it
                drives (at the cell it set off from or the cell it heads for), while the standard deviation across
                the segment at its end exceeds the clearance to that shelf over kClearanceSigmas. */
            bool steadyEnough(const RobotState &r, const Pose &belief) const
            {
                const Eigen::Matrix3d &P = r.view.belief.covariance;
                if (positionStd(P) > kMaxSteeringStd)
                    return false;
                const auto &wps = r.plan.waypoints;
                if (r.view.waypoint >= wps.size())
                    return true;
                const Vec2 to = wps[r.view.waypoint];
                double ux = to.x - r.segmentStart.x, uy = to.y - r.segmentStart.y;
                double length = std::hypot(ux, uy);
                if (length < 1e-9)
                {
                    ux = std::cos(belief.theta);
                    uy = std::sin(belief.theta);
                    length = 1.0;
                }
                if (!besideShelf(r.segmentStart, to, ux, uy))
                    return true;
                // Across the segment where the robot will be at its waypoint: the belief's offset now plus the
                // heading's error times the way left (the belief moves along its heading, the robot along its own).
                const double left = std::hypot(to.x - belief.x, to.y - belief.y);
                const double lateral = spreadAlong(P, {-uy / length, ux / length, std::min(left, length)});
                return lateral <= std::max(kMinSteeringStd, shelfClearance() / kClearanceSigmas);
            }

            /** The clearance a body on a one-cell aisle's centre line leaves to the shelves beside it (cells). */
            double shelfClearance() const
            {
                return 0.5 - sc_.limits.radius;
            }

            /** Standard deviation of the belief \e P along \e u (position and heading components). */
            static double spreadAlong(const Eigen::Matrix3d &P, const Eigen::Vector3d &u)
            {
                return std::sqrt(std::max(0.0, u.dot(P * u)));
            }

            /** Does a shelf (or the map's edge) lie beside the segment from \e from to \e to, of direction (ux, uy),
                at the cell of either end: across the grid axis nearest to that direction? */
            bool besideShelf(const Vec2 &from, const Vec2 &to, double ux, double uy) const
            {
                const bool alongX = std::abs(ux) >= std::abs(uy);
                for (const Vec2 &p : {from, to})
                {
                    const Cell c = cellOf(p);
                    for (const int side : {-1, 1})
                    {
                        const int x = alongX ? c.x : c.x + side, y = alongX ? c.y + side : c.y;
                        if (!world_.grid.inBounds(x, y) || world_.grid.blocked(x, y))
                            return true;
                    }
                }
                return false;
            }

            /** The robot's segment now starts at \e from (a cell centre of the plan when \e atCentre): a return to
                the previous segment's line ends with it. */
            static void startSegment(RobotState &r, const Vec2 &from, bool atCentre)
            {
                r.segmentStart = from;
                r.startsAtCentre = atCentre;
                r.recentring = false;
            }

            /** A new plan's first segment starts at the belief, or at the centre of the cell the robot is in when
                the plan's route begins at that cell, its waypoints begin past it, and the robot faces more than 45
                degrees away from its first move: it turns before it sets out (a robot that stopped where it was,
                off the cell's centre, when a task expired under it, and got a route planned from its cell), and the
                line it sets out on is the route's, between cell centres, the one that clears the shelves. A robot
                that faces its first move (a move under way) goes on from where it is. */
            static void startFirstSegment(RobotState &r)
            {
                const Vec2 belief{r.view.belief.mean.x(), r.view.belief.mean.y()};
                const auto &p = r.plan;
                const bool fromCentre =
                    !p.cells.empty() && !p.waypoints.empty() && cellOf(p.waypoints.front()) != p.cells.front() &&
                    cellOf(belief) == p.cells.front() &&
                    !facesWithin45(r.view.belief.mean.z(), cellCentre(p.cells.front()), p.waypoints.front());
                startSegment(r, fromCentre ? cellCentre(p.cells.front()) : belief, fromCentre);
            }

            /** Does heading \e theta point within 45 degrees of the direction from \e from to \e to? */
            static bool facesWithin45(double theta, const Vec2 &from, const Vec2 &to)
            {
                const double dx = to.x - from.x, dy = to.y - from.y;
                return std::cos(theta) * dx + std::sin(theta) * dy > std::sqrt(0.5) * std::hypot(dx, dy);
            }

            /** A robot that turned at a waypoint beside a shelf (or that sets out on a new plan from off the centre
                of its cell, startFirstSegment) may set out off its new segment's line: the turn
                counted as reached within waypointTolerance along the old direction, which is across the new one,
                and the belief moves while the robot keeps still after the turn (the LiDAR corrects the old
                direction, the one it constrained least). Line tracking closes such an offset only over
                lineLookahead, and the robot may pass the corner of the aisle it enters before. So a robot that is
                not yet under way on its segment (it stood still at the last step, or faces more than 45 degrees
                away from the segment), still within half a cell of the segment's start (the centre of the cell it
                is in), returns to the start when its believed offset from the line plus kClearanceSigmas standard
                deviations of its belief across the line exceeds the clearance its body leaves to the shelf on the
                centre line (0.5 - radius) and the offset itself exceeds kRecentreOffset (smaller offsets line
                tracking closes before the corner, and a belief as wide as the keep-still rule allows would
                otherwise send a robot back for any offset), until the offset is below kRecentredOffset; it turns
                in place there and sets out on the line. With the keep-still rule of
                steadyEnough, which bounds the spread, this bounds the offset too. A robot under way, on a straight
                run, tracks its line and never turns back towards the cell it left. Counted in recentres. */
            std::optional<Control> recentre(RobotState &r, const Pose &belief)
            {
                if (!r.startsAtCentre)
                    return std::nullopt;  // the segment starts where the plan found the robot
                const Vec2 from = r.segmentStart, to = r.plan.waypoints[r.view.waypoint];
                const double dx = to.x - from.x, dy = to.y - from.y;
                const double length = std::hypot(dx, dy);
                if (length < 1e-9)
                    return std::nullopt;
                const double ux = dx / length, uy = dy / length;
                const double px = belief.x - from.x, py = belief.y - from.y;
                const double offset = std::abs(px * uy - py * ux);
                if (!r.recentring)
                {
                    const bool underWay = r.translated && facesWithin45(belief.theta, from, to);
                    if (underWay || offset <= kRecentreOffset || std::hypot(px, py) >= 0.5)
                        return std::nullopt;
                    const double spread = spreadAlong(r.view.belief.covariance, {-uy, ux, 0.0});
                    if (offset <= shelfClearance() - kClearanceSigmas * spread || !besideShelf(from, to, ux, uy))
                        return std::nullopt;
                    r.recentring = true;
                    ++result_.metrics.recentres;
                }
                if (offset < kRecentredOffset)
                {
                    r.recentring = false;
                    return std::nullopt;
                }
                // Speed as if the start were kRecentreSpeedMargin further on: v = k_v d would creep over the last
                // hundredths for seconds.
                const double d = std::hypot(from.x - belief.x, from.y - belief.y);
                const double beyond = (d + kRecentreSpeedMargin) / std::max(d, 1e-9);
                const Vec2 speedTarget{belief.x + beyond * (from.x - belief.x),
                                       belief.y + beyond * (from.y - belief.y)};
                return steerTowards(belief, from, speedTarget, sc_.controller, sc_.limits);
            }

            /** A robot held at the gate of its first waypoint may be anywhere in its start cell (a new plan
                arrives while it is between cells); it waits at the cell's centre, which is where the plan puts it
                and what keeps it delta_min away from robots passing through the neighbouring cells. */
            Control holdInStartCell(const RobotState &r, const Pose &belief) const
            {
                const Vec2 c = cellCentre(nearestFreeCell(world_.planning, r.segmentStart));
                if (std::hypot(c.x - belief.x, c.y - belief.y) < sc_.controller.waypointTolerance)
                    return {};
                return steerTowards(belief, c, c, sc_.controller, sc_.limits);
            }

            /** A robot pressed against an obstacle corner (odometry reports its translation blocked) would keep
                pushing along the same line towards its waypoint; it first returns to the centre of its cell, from
                which the plan's moves between cell centres are clear. */
            std::optional<Control> backOff(int i, const Pose &belief)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                if (!r.backOff && r.blockedSteps >= kBumpSteps)
                {
                    r.backOff = cellCentre(nearestFreeCell(world_.planning, {belief.x, belief.y}));
                    r.blockedSteps = 0;
                }
                if (!r.backOff)
                    return std::nullopt;
                const Vec2 c = *r.backOff;
                if (std::hypot(c.x - belief.x, c.y - belief.y) < sc_.controller.waypointTolerance ||
                    r.blockedSteps >= kBumpSteps)
                {
                    r.backOff.reset();  // back at the centre, or blocked again: resume the plan
                    r.blockedSteps = 0;
                    startSegment(r, {belief.x, belief.y}, false);
                    return std::nullopt;
                }
                return steerTowards(belief, c, c, sc_.controller, sc_.limits);
            }

            /** Last waypoint of the straight run through the current one: the robot need not slow down before.
                The run's direction is the next plan edge when there is one (waypoints are cell centres, so edges
                are exact); approaching the first waypoint from the belief, a lateral offset of a few hundredths
                must not end the run, so the approach only has to point roughly the same way (within about 24 deg). */
            static std::size_t straightRunEnd(const RobotState &r)
            {
                const auto &wps = r.plan.waypoints;
                const std::size_t k = r.view.waypoint;
                const Vec2 from = k > 0 ? wps[k - 1] : r.segmentStart;
                const auto parallel = [](double dx, double dy, double ex, double ey, double slack)
                {
                    const double norm = std::hypot(dx, dy) * std::hypot(ex, ey);
                    return norm > 0 && dx * ex + dy * ey > 0 && std::abs(dx * ey - dy * ex) <= slack * norm;
                };
                if (k + 1 >= wps.size() || !parallel(wps[k].x - from.x, wps[k].y - from.y, wps[k + 1].x - wps[k].x,
                                                     wps[k + 1].y - wps[k].y, k > 0 ? 1e-9 : 0.4))
                    return k;
                const double dx = wps[k + 1].x - wps[k].x, dy = wps[k + 1].y - wps[k].y;
                std::size_t m = k + 1;
                while (m + 1 < wps.size() && parallel(dx, dy, wps[m + 1].x - wps[m].x, wps[m + 1].y - wps[m].y, 1e-9))
                    ++m;
                return m;
            }

            bool atEnd(const RobotState &r, const Pose &belief) const
            {
                const auto &wps = r.plan.waypoints;
                return r.view.waypoint + 1 == wps.size() &&
                       std::hypot(wps.back().x - belief.x, wps.back().y - belief.y) < sc_.controller.arrivalTolerance;
            }

            bool gateOpen(int i, std::size_t index, int step, double t)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                if (coordinator_.mayProceed(i, index, snapshot(step, t, ReplanReason::Blocked)))
                {
                    r.gateWait = 0.0;
                    r.gateReported = false;
                    return true;
                }
                r.view.activity = RobotActivity::Waiting;
                r.gateWait += sc_.dt;
                if (r.gateWait > options_.gateTimeout && !r.gateReported)
                {
                    r.gateReported = true;
                    requestReplan(ReplanReason::Blocked);
                }
                return false;
            }

            void checkDeviation(RobotState &r, const Pose &belief)
            {
                const Vec2 p{belief.x, belief.y};
                if (!r.deviationReported && distanceToSegment(p, r.segmentStart, r.plan.waypoints[r.view.waypoint]) >
                                                options_.deviationTolerance)
                {
                    r.deviationReported = true;
                    requestReplan(ReplanReason::Deviation);
                }
            }

            /** At the end of the plan: serve the held task if its window allows, or stop. */
            Control arrive(int i, double t)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                const int j = r.view.task;
                if (j < 0)
                {
                    r.view.activity = RobotActivity::Idle;
                    return {};
                }
                const Task &task = world_.tasks[static_cast<std::size_t>(j)];
                if (t < task.release)
                {
                    r.view.activity = RobotActivity::Waiting;
                    return {};
                }
                if (t + task.duration > task.deadline + 1e-9)
                {
                    resolveTask(j, TaskStatus::Expired);
                    return {};
                }
                r.view.activity = RobotActivity::Serving;
                r.view.busyUntil = t + task.duration;
                tasks_[static_cast<std::size_t>(j)] = TaskStatus::InService;
                result_.servedBy[static_cast<std::size_t>(j)] = i;
                return {};
            }

            /** Task j's success draw, uniform in [0, 1), from a generator keyed by (seed, j): the same for every
                policy on the seed, whatever the order in which tasks complete (common random numbers). */
            double successDraw(int j) const
            {
                const std::uint64_t key = mix64(world_.seed) ^ static_cast<std::uint64_t>(RandomStream::Outcomes);
                std::mt19937_64 rng(mix64(mix64(key) ^ static_cast<std::uint64_t>(j)));
                return uniform(rng, 0.0, 1.0);
            }

            void completeService(int i)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                const int j = r.view.task;
                const Task &task = world_.tasks[static_cast<std::size_t>(j)];
                const bool success = successDraw(j) < task.success;
                if (success)
                {
                    ++result_.metrics.tasksCompleted;
                    result_.metrics.totalUtility += task.utility;
                }
                else
                    ++result_.metrics.tasksFailed;
                r.view.activity = RobotActivity::Idle;  // resolveTask() also clears the plan
                resolveTask(j, success ? TaskStatus::Succeeded : TaskStatus::Failed);
            }

            void advanceRobot(int i, int step, double t)
            {
                RobotState &r = robots_[static_cast<std::size_t>(i)];
                const Control command = guardSeparation(i, decide(i, step, t));
                r.translated = command.v != 0.0;
                Control executed = command;
                // Common random numbers: every robot draws its noise at every step, moving or not, so robot i's
                // noise at step k is the same draw for every policy on the seed (robots advance in id order);
                // a robot at rest does not drift.
                const double noiseV = gaussian(actuationRng_, sc_.noise.sigmaV);
                const double noiseOmega = gaussian(actuationRng_, sc_.noise.sigmaOmega);
                if (command.v != 0.0 || command.omega != 0.0)
                {
                    executed.v += noiseV;
                    executed.omega += noiseOmega;
                }
                const Pose next = integrate(r.truth, executed, sc_.dt);
                // What odometry reports: the commanded control, or, when the step was blocked, no translation
                // (the wheels did not advance) and the rotation only if it happened.
                Control odometry = command;
                const bool reverted = collisions_.collides(next);
                if (!reverted)
                {
                    result_.metrics.distance += std::abs(executed.v) * sc_.dt;
                    r.truth = next;
                    r.blockedSteps = 0;
                }
                else
                {
                    // §III-F: revert to the previous position. The rotation is kept when it is free on its own,
                    // or a robot pressed against a wall would repeat the same blocked step forever.
                    ++result_.metrics.obstacleHits;
                    const Pose turned{r.truth.x, r.truth.y, next.theta};
                    const bool rotated = !collisions_.collides(turned);
                    if (rotated)
                        r.truth = turned;
                    odometry = {0.0, rotated ? command.omega : 0.0};
                    if (command.v != 0.0)
                        ++r.blockedSteps;
                }
                r.localizer->step(step, r.truth, odometry, sc_.dt, sensorRng_);
                r.view.belief = r.localizer->belief();
                if (!r.view.belief.mean.allFinite() || !r.view.belief.covariance.allFinite())
                    throw RuntimeFailure("robot " + std::to_string(i) + ": belief became non-finite at step " +
                                         std::to_string(step));
                spread_[static_cast<std::size_t>(i)] = positionSpread(r.view.belief);
                accumulateEstimationError(r);
                if (options_.record)
                    result_.trajectories[static_cast<std::size_t>(i)].push_back(r.truth);
                if (options_.trace)
                {
                    TraceRow row{step,          (step + 1) * sc_.dt, i,           r.truth,  command,
                                 r.view.belief, r.view.activity,     r.view.task, reverted, {}};
                    if (options_.traceScans)
                        row.scan = r.localizer->lastScanEndpoints();
                    options_.trace(row);
                }
            }

            /** sqrt(trace) of the belief's position covariance: at least its standard deviation along any line. */
            static double positionSpread(const Belief &b)
            {
                return std::sqrt(std::max(0.0, b.covariance(0, 0) + b.covariance(1, 1)));
            }

            /** The separation guard on the belief means (separationAllows against every robot near enough to
                matter): a translation that would bring robot i's mean within delta_min plus kSeparationSigmas
                standard deviations of a neighbour's is held, and the robot stands still (no rotation either: a robot
                commanded to turn draws the actuation noise of a moving one, whose translation noise would carry a
                held robot towards its neighbour, step after step), and waits until the
                beliefs have narrowed or the neighbour has moved on. Counted in separation_holds. Only for a coordinator
                that guardsSeparation(). */
            Control guardSeparation(int i, const Control &u)
            {
                if (u.v == 0.0 || !guards_)
                    return u;
                const auto iu = static_cast<std::size_t>(i);
                const Belief &mine = robots_[iu].view.belief;
                const double theta = mine.mean.z();
                const Vec2 next{mine.mean.x() + u.v * std::cos(theta) * sc_.dt,
                                mine.mean.y() + u.v * std::sin(theta) * sc_.dt};
                for (std::size_t j = 0; j < robots_.size(); ++j)
                {
                    if (j == iu)
                        continue;
                    const Belief &other = robots_[j].view.belief;
                    // Beyond this reach along either axis the guard passes: the projected deviation is at most the
                    // spread of either belief, and the mean moves less than |v| dt in one step.
                    const double reach =
                        sc_.limits.deltaMin + std::abs(u.v) * sc_.dt + kSeparationSigmas * (spread_[iu] + spread_[j]);
                    if (std::abs(mine.mean.x() - other.mean.x()) >= reach ||
                        std::abs(mine.mean.y() - other.mean.y()) >= reach)
                        continue;
                    if (!separationAllows(mine, next, other, sc_.limits.deltaMin, kSeparationSigmas))
                    {
                        ++result_.metrics.separationHolds;
                        return {};
                    }
                }
                return u;
            }

            /** Squared position and heading errors and the NEES of the belief against the truth. */
            void accumulateEstimationError(const RobotState &r)
            {
                const Eigen::Vector3d e(r.truth.x - r.view.belief.mean.x(), r.truth.y - r.view.belief.mean.y(),
                                        wrapAngle(r.truth.theta - r.view.belief.mean.z()));
                squaredPosition_ += e.head<2>().squaredNorm();
                squaredHeading_ += e.z() * e.z();
                ++errorSamples_;
                const Eigen::LDLT<Eigen::Matrix3d> ldlt(r.view.belief.covariance);
                if (ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.vectorD().minCoeff() > 1e-300)
                    neesSum_ += e.dot(ldlt.solve(e));
                else
                    neesValid_ = false;
            }

            /** Eq. (19) on the true positions: the per-step count, and contact events per pair. */
            void countSeparations()
            {
                const std::size_t n = robots_.size();
                const double d = sc_.limits.deltaMin;
                for (std::size_t a = 0; a < n; ++a)
                    for (std::size_t b = a + 1; b < n; ++b)
                    {
                        const double dx = robots_[a].truth.x - robots_[b].truth.x;
                        const double dy = robots_[a].truth.y - robots_[b].truth.y;
                        // hypot(dx, dy) >= max(|dx|, |dy|) exactly, so the cheap test decides the far pairs alike.
                        const bool close = std::abs(dx) < d && std::abs(dy) < d && std::hypot(dx, dy) < d;
                        const std::size_t key = a * n + b;
                        if (close)
                        {
                            ++result_.metrics.collisionSteps;
                            if (!inContact_[key])
                                ++result_.metrics.collisionEvents;
                        }
                        inContact_[key] = close;
                    }
            }

            /** Throughput over the simulated time, the tasks still open, and the per-event planning times. */
            void lifelongMetrics(int steps)
            {
                EpisodeMetrics &m = result_.metrics;
                const double minutes = steps * sc_.dt / 60.0;
                m.throughputPerMinute = minutes > 0 ? m.tasksCompleted / minutes : 0.0;
                m.utilityPerMinute = minutes > 0 ? m.totalUtility / minutes : 0.0;
                m.openTasksAtEnd = static_cast<int>(std::count_if(
                    tasks_.begin(), tasks_.end(),
                    [](TaskStatus s)
                    { return s == TaskStatus::Open || s == TaskStatus::Held || s == TaskStatus::InService; }));
                std::vector<double> times;
                for (const ReplanEvent &e : result_.replanEvents)
                    times.push_back(e.planningSeconds);
                std::sort(times.begin(), times.end());
                if (!times.empty())
                {
                    m.planningTimeMean = m.planningTime / static_cast<double>(times.size());
                    m.planningTimeP95 = times[percentileRank(times.size(), 0.95)];
                    m.planningTimeMax = times.back();
                }
            }

            void finish(int steps)
            {
                EpisodeMetrics &m = result_.metrics;
                m.steps = steps;
                m.utilityPerDistance = m.distance > 0 ? m.totalUtility / m.distance : 0.0;
                m.utilityPerStep = steps > 0 ? m.totalUtility / steps : 0.0;
                lifelongMetrics(steps);
                if (errorSamples_ > 0)
                {
                    m.positionRmse = std::sqrt(squaredPosition_ / errorSamples_);
                    m.headingRmse = std::sqrt(squaredHeading_ / errorSamples_);
                    m.meanNees = neesValid_ ? neesSum_ / errorSamples_ : std::numeric_limits<double>::quiet_NaN();
                }
                result_.taskStatus = tasks_;
                for (const RobotState &r : robots_)
                {
                    result_.finalBeliefs.push_back(r.view.belief);
                    result_.finalScans.push_back(r.localizer->lastScanEndpoints());
                }
            }

            const World &world_;
            const Scenario &sc_;
            Coordinator &coordinator_;
            const EpisodeOptions &options_;
            CollisionWorld collisions_;
            std::mt19937_64 actuationRng_, sensorRng_;
            std::vector<RobotState> robots_;
            std::vector<TaskStatus> tasks_;
            std::vector<int> holder_;
            std::vector<bool> released_;
            std::size_t nextReveal_{0};  // the next task the pool rule reveals
            int revealedOpen_{0};        // revealed, unresolved tasks under the pool rule
            std::vector<bool> inContact_;
            std::vector<double> spread_;  // positionSpread() of every robot's current belief
            bool guards_{false};          // the coordinator's guardsSeparation()
            double squaredPosition_{0.0}, squaredHeading_{0.0}, neesSum_{0.0};
            long errorSamples_{0};
            bool neesValid_{true};
            bool pending_{false};
            ReplanReason reason_{ReplanReason::Start};
            EpisodeResult result_;
        };
    }  // namespace

    const char *toString(ReplanReason reason)
    {
        switch (reason)
        {
            case ReplanReason::Start:
                return "start";
            case ReplanReason::TaskResolved:
                return "task_resolved";
            case ReplanReason::TaskReleased:
                return "task_released";
            case ReplanReason::Deviation:
                return "deviation";
            case ReplanReason::Blocked:
                return "blocked";
            case ReplanReason::Unfinished:
                return "unfinished";
        }
        return "unknown";
    }

    EpisodeResult runEpisode(const World &world, Coordinator &coordinator, const EpisodeOptions &options)
    {
        return EpisodeRun(world, coordinator, options).run();
    }
}  // namespace fleet
