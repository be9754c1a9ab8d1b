#include "allocation/policies/CoordinatedPolicy.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_set>
#include <sstream>

#include "allocation/AllocationProblem.h"
#include "allocation/AllocatorRegistry.h"
#include "allocation/io/InstanceYaml.h"
#include "core/Error.h"
#include "core/io/YamlFields.h"
#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/mapf/MapfSetup.h"
#include "planners/mapf/PlanCheck.h"
#include "planners/mapf/SolveMapf.h"
#include "planners/pmcbs/PMCBS.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/registry/PlannerSpec.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"

namespace fleet
{
    namespace
    {
        constexpr int kParkSteps = 100000;            // a parked robot holds its cell until the next plan
        constexpr double kPlanningTimeLimit = 1.0;    ///< each independent path of the fallback
        constexpr double kPlanningBudget = 0.5;       ///< policy.planning_budget's default (s)
        constexpr double kAllocationBudget = 0.5;     ///< policy.allocation_budget's default (s)
        constexpr int kMaxPlanningWork = 1000000000;  ///< policy.planning_work's upper bound

        /** One event's planning budget. With a work budget (policy.planning_work > 0) it runs out after that many
            termination checks of the joint planner or of SIPP, which check at fixed points of their searches, so
            the outcome is the same on every machine; the wall-clock budget (policy.planning_budget) stays as a
            hard cap, and when it is what stops planning the event records it (PlanSource::wallClockStop). Without
            a work budget the wall clock alone bounds the event. */
        class EventBudget
        {
        public:
            using Clock = std::chrono::steady_clock;
            EventBudget(double seconds, long work)
                : deadline_(Clock::now() +
                            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)))
                , work_(work)
            {
            }
            /** One termination check: true once the budget has run out (and from then on). */
            bool exhausted()
            {
                if (work_ > 0 && ++checks_ > work_)
                    return true;
                if (!wall_ && Clock::now() > deadline_)
                    wall_ = true;
                return wall_;
            }
            bool wallClockStopped() const
            {
                return wall_;
            }

        private:
            Clock::time_point deadline_;
            long work_;
            long checks_{0};
            bool wall_{false};
        };

        /** The planner of the independent-path fallback. */
        const char *const kIndependentPlanner = "GridAStar";

        /** The travel-time model the allocation plans with. Executed legs are late, never much early: robots
            turn in place at corners and wait at the execution gates for the robots planned before them, which
            nominal times (distance / nominal speed) leave out. A leg takes its nominal time with probability
            0.5, 1.3 times it with 0.3 and 1.7 times it with 0.2, so SCoBA's expected utility prefers plans with
            slack before deadlines (docs/bench.md, "What makes scoba-cbs work"). The scenario's
            `policy.travel_uncertainty` replaces it. */
        allocation::TravelModel executionTravelModel()
        {
            return allocation::TravelModel::discrete({{0.5, 1.0}, {0.3, 1.3}, {0.2, 1.7}});
        }

        /** The OMPL status by its enumerator's name (OMPL's own text has none for some statuses). */
        std::string statusName(const ompl::base::PlannerStatus &status)
        {
            switch (ompl::base::PlannerStatus::StatusType(status))
            {
                case ompl::base::PlannerStatus::INVALID_START:
                    return "INVALID_START";
                case ompl::base::PlannerStatus::INVALID_GOAL:
                    return "INVALID_GOAL";
                case ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
                    return "UNRECOGNIZED_GOAL_TYPE";
                case ompl::base::PlannerStatus::APPROXIMATE_SOLUTION:
                    return "APPROXIMATE_SOLUTION";
                case ompl::base::PlannerStatus::CRASH:
                    return "CRASH";
                case ompl::base::PlannerStatus::ABORT:
                    return "ABORT";
                default:
                    break;
            }
            return status.asString();
        }

        /** True when the timed cell paths (one cell per step) put two robots in one cell at one step or swap two
            robots across an edge. A robot stays on its last cell for \e hold[i] steps after its path ends. */
        bool cellsMeet(const std::vector<std::vector<Cell>> &paths, const std::vector<int> &hold)
        {
            std::size_t horizon = 0;
            for (std::size_t i = 0; i < paths.size(); ++i)
                horizon = std::max(horizon, paths[i].size() + static_cast<std::size_t>(std::min(hold[i], 200)));
            auto at = [&](std::size_t i, std::size_t t, Cell &c)
            {
                if (t < paths[i].size())
                    c = paths[i][t];
                else if (t < paths[i].size() + static_cast<std::size_t>(hold[i]))
                    c = paths[i].back();
                else
                    return false;
                return true;
            };
            for (std::size_t t = 0; t < horizon; ++t)
                for (std::size_t a = 0; a < paths.size(); ++a)
                    for (std::size_t b = a + 1; b < paths.size(); ++b)
                    {
                        Cell ca, cb, na, nb;
                        if (!at(a, t, ca) || !at(b, t, cb))
                            continue;
                        if (ca == cb)
                            return true;
                        if (at(a, t + 1, na) && at(b, t + 1, nb) && na == cb && nb == ca)
                            return true;
                    }
            return false;
        }

        /** Route = start cell followed by the cells of \e timed with consecutive repeats (waits) dropped;
            \e steps gets the planned step at which each is reached. */
        void compress(const Cell &start, const std::vector<Cell> &cells, const std::vector<int> &times,
                      std::vector<Cell> &route, std::vector<int> &steps)
        {
            route.assign(1, start);
            steps.assign(1, 0);
            for (std::size_t k = 0; k < cells.size(); ++k)
                if (cells[k] != route.back())
                {
                    route.push_back(cells[k]);
                    steps.push_back(times[k]);
                }
        }
    }  // namespace

    CoordinatedPolicy::CoordinatedPolicy(std::string name, const ComponentSpec &allocator, const ComponentSpec &planner)
        : name_(std::move(name))
        , allocatorName_(allocator.name)
        , plannerName_(planner.name)
        , plannerParams_(planner.paramMap())
    {
        allocator_ = allocation::AllocatorRegistry::instance().create(allocator, "--allocator");
        planners::checkJointPlannerSpec(planner, "--planner");
    }

    void CoordinatedPolicy::reset(const World &world)
    {
        world_ = &world;
        regions_ = std::make_unique<planners::RegionGraph>(world.planning);
        plannedRegions_.reset();
        source_ = PlanSource();
        fallbacks_ = 0;
        cellRepairs_ = 0;
        offPlanStarts_ = 0;
        cyclicPlans_ = 0;
        graph_ = execution::ActionDependencyGraph();
        offset_.clear();
        // The parameters must suit the planner: try them once on a one-robot problem of this world.
        if (!plannerParams_.empty() && world.planning.freeCount() > 0)
        {
            planners::MapfProblem probe;
            probe.grid = world.planning;
            const Cell free = nearestFreeCell(world.planning, {0.5, 0.5});
            probe.starts = {free};
            probe.goals = {free};
            const auto ompl = planners::makeOmplProblem(probe, planners::PlannerSpace::Joint);
            planners::applyPlannerParams(*planners::PlannerRegistry::instance().create(plannerName_, ompl.si),
                                         plannerParams_);
        }
        regionPaths_.assign(world.starts.size(), {});
        travelModel_ = executionTravelModel();
        const YAML::Node &section = world.scenario.policy;
        if (section && section.IsMap() && section["travel_uncertainty"])
            travelModel_ = allocation::readTravelModel(section["travel_uncertainty"], world.scenario.source,
                                                       "policy.travel_uncertainty");
        readPolicyOptions(world);
        budgetOverruns_ = 0;
        unplanned_ = 0;
        allocationCuts_ = 0;
        allocator_->setCallBudget(allocationBudget_);  // one-pass rules cannot stop: their overruns are counted
        absoluteSteps_.clear();
        planTask_.assign(world.starts.size(), -1);
        settled_.assign(world.starts.size(), 0);
        reservedTask_.assign(world.starts.size(), -1);
        settledCell_.assign(world.starts.size(), Cell{});
        openBefore_.clear();
        mustPlan_.assign(world.starts.size(), 1);
        gridGraph_.reset();
        table_.reset();
        if (scope_ == ReplanScope::Changed)
        {
            gridGraph_ = std::make_unique<planners::GridGraph>(world.planning);
            table_ = std::make_unique<planners::SafeIntervalTable>(gridGraph_->cellCount(), window_);
        }
    }

    void CoordinatedPolicy::readPolicyOptions(const World &world)
    {
        scope_ = ReplanScope::All;
        budget_ = kPlanningBudget;
        allocationBudget_ = kAllocationBudget;
        work_ = 0;
        window_ = -1;
        candidates_ = 0;
        const YAML::Node &section = world.scenario.policy;
        if (!section || !section.IsMap())
            return;
        const YamlFields fields(world.scenario.source);
        if (const YAML::Node n = fields.child(section, "replan", "policy.replan", false))
            scope_ = fields.choice<ReplanScope>(n, "policy.replan",
                                                {{"all", ReplanScope::All}, {"changed", ReplanScope::Changed}});
        budget_ = fields.number(section, "planning_budget", "policy.planning_budget", kPlanningBudget, 0.001, 60.0);
        allocationBudget_ =
            fields.number(section, "allocation_budget", "policy.allocation_budget", kAllocationBudget, 0.0, 3600.0);
        work_ = fields.integer(section, "planning_work", "policy.planning_work", 0, 0, kMaxPlanningWork);
        window_ = fields.integer(section, "window", "policy.window", 0, 0, 1000000);
        candidates_ = fields.integer(section, "candidates", "policy.candidates", 0, 0, 1000000);
        if (window_ == 0)
            window_ = -1;
    }

    std::vector<Cell> CoordinatedPolicy::committedStarts(const Snapshot &snap,
                                                         std::vector<std::optional<Cell>> &leaving)
    {
        std::vector<Cell> starts(snap.robots.size());
        leaving.assign(snap.robots.size(), std::nullopt);
        for (std::size_t i = 0; i < snap.robots.size(); ++i)
        {
            const Vec2 belief{snap.robots[i].belief.mean.x(), snap.robots[i].belief.mean.y()};
            starts[i] = nearestFreeCell(world_->planning, belief);
            if (i >= graph_.robotCount())
                continue;  // the first plan: from the cells of the beliefs
            const int r = static_cast<int>(i);
            const Cell committed = graph_.committedCell(r);
            const Vec2 c = cellCentre(committed);
            if (std::hypot(belief.x - c.x, belief.y - c.y) > 1.0)
            {
                ++offPlanStarts_;
                continue;
            }
            starts[i] = committed;
            if (graph_.inFlight(r))
                leaving[i] = graph_.route(r)[graph_.started(r) - 1];
        }
        return starts;
    }

    std::vector<CoordinatedPolicy::Goal> CoordinatedPolicy::chooseGoals(const Snapshot &snap,
                                                                        const std::vector<Cell> &starts,
                                                                        const std::vector<std::optional<Cell>> &parked)
    {
        const double v = world_->scenario.limits.nominalSpeed;
        std::vector<Goal> goals(snap.robots.size());
        for (std::size_t i = 0; i < snap.robots.size(); ++i)
        {
            const RobotView &r = snap.robots[i];
            Goal &g = goals[i];
            g.start = starts[i];
            g.goal = g.start;
            if (r.task < 0)
                continue;
            const Task &t = world_->tasks[static_cast<std::size_t>(r.task)];
            g.task = r.task;
            g.goal = t.cell;
            g.deadline = t.deadline;
            g.utility = t.utility;
            if (r.activity == RobotActivity::Serving)
            {
                g.start = t.cell;
                g.holdSteps = static_cast<int>(std::ceil((r.busyUntil - snap.time) * v));
            }
            else
            {
                const int moves = std::max(0, world_->travel->steps(t.cell, g.start));
                const double wait = std::max(0.0, t.release - (snap.time + moves / v));
                g.holdSteps = static_cast<int>(std::ceil((wait + t.duration) * v));
            }
        }
        // A task allocated at an earlier event to a robot the planning budget left unplanned stays its goal, unless
        // another robot's task now holds its cell.
        std::vector<Cell> goalCells;
        for (const Goal &g : goals)
            if (g.task >= 0)
                goalCells.push_back(g.goal);
        for (std::size_t i = 0; i < goals.size() && i < reservedTask_.size(); ++i)
            if (const int j = reservedTask_[i];
                goals[i].task < 0 && j >= 0 && snap.tasks[static_cast<std::size_t>(j)] == TaskStatus::Open)
            {
                const Cell cell = world_->tasks[static_cast<std::size_t>(j)].cell;
                if (std::find(goalCells.begin(), goalCells.end(), cell) != goalCells.end())
                    continue;
                assignTask(goals[i], j, snap.time);
                goalCells.push_back(cell);
            }
        allocateOpenTasks(snap, goals);
        // The cells a parking robot may not take, one flag per cell of the grid: with thousands of open tasks a
        // list searched at every cell of every parking robot's search made an event of 1000 robots take seconds.
        const OccupancyGrid &grid = world_->planning;
        std::vector<char> taken(static_cast<std::size_t>(grid.cellCount()), 0);
        const auto take = [&](const Cell &c) { taken[static_cast<std::size_t>(grid.index(c))] = 1; };
        for (const Goal &g : goals)
            take(g.goal);
        for (std::size_t j = 0; j < snap.tasks.size(); ++j)
            if (!resolved(snap.tasks[j]))
                take(world_->tasks[j].cell);
        // A parked robot holds its cell until the next plan, at the latest to the episode's end: a longer hold
        // would only lengthen the plans of robots that wait for its region past the end.
        const double left = std::max(0.0, world_->scenario.maxSteps * world_->scenario.dt - snap.time);
        const int parkSteps = static_cast<int>(std::min<double>(kParkSteps, std::ceil(left * v) + 1));
        for (std::size_t i = 0; i < goals.size(); ++i)
            if (goals[i].task < 0 && i < parked.size() && parked[i])
            {
                goals[i].park = true;
                goals[i].goal = *parked[i];
                goals[i].holdSteps = parkSteps;
                take(goals[i].goal);
            }
        for (std::size_t i = 0; i < goals.size(); ++i)
            if (Goal &g = goals[i]; g.task < 0 && !g.park)
            {
                g.park = true;
                g.goal = parkingCell(g.start, taken);
                g.holdSteps = parkSteps;
                take(g.goal);
            }
        return goals;
    }

    void CoordinatedPolicy::allocateOpenTasks(const Snapshot &snap, std::vector<Goal> &goals)
    {
        // With `replan: changed` a kept plan ends holding its task's cell, so SIPP finds no path into the cell of
        // a busy robot's task until that robot has left it: an open task there (tasks may share a cell) waits for
        // the event that frees the cell instead of stranding a free robot without a path.
        std::vector<Cell> held;
        std::vector<char> goalOfSome(snap.tasks.size(), 0);  // reserved for a robot (see chooseGoals)
        for (const Goal &g : goals)
            if (g.task >= 0)
            {
                goalOfSome[static_cast<std::size_t>(g.task)] = 1;
                if (scope_ == ReplanScope::Changed)
                    held.push_back(g.goal);
            }
        std::sort(held.begin(), held.end());
        std::vector<Task> open;
        for (std::size_t j = 0; j < snap.tasks.size(); ++j)
        {
            if (snap.tasks[j] != TaskStatus::Open || goalOfSome[j])
                continue;
            if (std::binary_search(held.begin(), held.end(), world_->tasks[j].cell))
                openBefore_.erase(world_->tasks[j].id);  // news again when its cell is free
            else
                open.push_back(world_->tasks[j]);
        }
        if (open.empty())
            return;
        std::map<int, int> indexOfId;
        for (std::size_t j = 0; j < world_->tasks.size(); ++j)
            indexOfId[world_->tasks[j].id] = static_cast<int>(j);
        // Each robot enters the allocation where and when it will be free: busy robots after their task. Distances
        // are read from the fields of the task cells (4-connected BFS is symmetric), which the travel-time cache
        // holds anyway, not from fields of the robots' ever-changing cells.
        const double v = world_->scenario.limits.nominalSpeed;
        std::vector<allocation::RobotStart> robots;
        for (std::size_t i = 0; i < goals.size(); ++i)
        {
            const Goal &g = goals[i];
            double ready = snap.time;
            if (g.task >= 0)
                ready += (std::max(0, world_->travel->steps(g.goal, g.start)) + g.holdSteps) / v;
            robots.push_back({static_cast<int>(i), g.goal, ready});
        }
        if (candidates_ > 0 && !boundProblem(goals, robots, open))
            return;
        const auto problem =
            allocation::AllocationProblem::fromTravelTimes(robots, open, *world_->travel, travelModel_, snap.time);
        const auto begin = std::chrono::steady_clock::now();
        const auto result = allocator_->allocate(problem);
        const bool over =
            allocationBudget_ > 0.0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count() >= allocationBudget_;
        if (result.clockStopped || over)
        {
            // A clock cut part of it (its outcome then depends on the machine's speed: SCoBA's CBBA warm start,
            // for one, has half the budget), or it ran over the budget without being able to stop: counted.
            ++allocationCuts_;
            source_.allocationCut = true;
            source_.wallClockStop = source_.wallClockStop || result.clockStopped;
        }
        for (const auto &a : result.assignments)
        {
            Goal &g = goals[static_cast<std::size_t>(a.robot)];
            if (g.task >= 0 || a.plan.empty() || !a.plan.front().onTime)
                continue;  // busy robots keep their committed task; the rest of a plan is not committed
            const int j = indexOfId.at(a.plan.front().task);
            const Task &t = world_->tasks[static_cast<std::size_t>(j)];
            if (candidates_ > 0)
                settled_[static_cast<std::size_t>(a.robot)] = 0;  // taken or not, it takes part again
            if (scope_ == ReplanScope::Changed)
            {
                // Two tasks of one cell given to two robots: the first robot's plan would hold the cell.
                const auto at = std::lower_bound(held.begin(), held.end(), t.cell);
                if (at != held.end() && *at == t.cell)
                    continue;
                held.insert(at, t.cell);
            }
            if (candidates_ > 0)
                openBefore_.erase(t.id);  // if it comes back, it is news again
            assignTask(g, j, snap.time);
        }
    }

    void CoordinatedPolicy::assignTask(Goal &g, int j, double now) const
    {
        const double v = world_->scenario.limits.nominalSpeed;
        const Task &t = world_->tasks[static_cast<std::size_t>(j)];
        g.task = j;
        g.goal = t.cell;
        g.deadline = t.deadline;
        g.utility = t.utility;
        const int moves = std::max(0, world_->travel->steps(t.cell, g.start));
        g.holdSteps = static_cast<int>(std::ceil((std::max(0.0, t.release - (now + moves / v)) + t.duration) * v));
    }

    bool CoordinatedPolicy::boundProblem(const std::vector<Goal> &goals, std::vector<allocation::RobotStart> &robots,
                                         std::vector<Task> &open)
    {
        // A bounded problem: the robots without a task that something concerns (fresh below), the candidates_ open
        // tasks each of them reaches first, and for each of those tasks the candidates_ robots that reach it first
        // (nominal travel from where and when each is free, ties by robot). Busy robots take part at their tasks'
        // cells and ready times: only a free robot's first task is committed, but a task that a busy robot reaches
        // sooner stays with it, so free robots are not sent across the map to tasks the fleet serves better later.
        // A free robot is fresh unless an earlier allocation left it without a task in the cell it still holds; a
        // settled one takes part again when it is among the candidates_ free robots nearest to a task that was not
        // open at the last allocation (newly revealed, given back, or no longer held by a busy robot's cell).
        const double v = world_->scenario.limits.nominalSpeed;
        const auto k = static_cast<std::size_t>(candidates_);
        std::vector<std::size_t> free;
        for (std::size_t q = 0; q < robots.size(); ++q)
            if (goals[static_cast<std::size_t>(robots[q].id)].task < 0)
                free.push_back(q);
        // Arrival of robot r at open task j; each task's distance field is looked up once.
        std::vector<const DistanceField *> fields(open.size(), nullptr);
        const auto arrival = [&](std::size_t j, const allocation::RobotStart &r)
        {
            if (!fields[j])
                fields[j] = &world_->travel->from(open[j].cell);
            return fields[j]->reachable(r.cell) ? r.ready + fields[j]->steps(r.cell) / v
                                                : std::numeric_limits<double>::infinity();
        };
        const auto nearest =
            [](std::vector<std::pair<double, std::size_t>> &ranked, std::size_t count, std::vector<char> &chosen)
        {
            const auto end = ranked.begin() + static_cast<std::ptrdiff_t>(std::min(count, ranked.size()));
            std::partial_sort(ranked.begin(), end, ranked.end());
            for (auto it = ranked.begin(); it != end; ++it)
                chosen[it->second] = 1;
        };
        std::vector<char> concerned(robots.size(), 0);
        for (const std::size_t q : free)
        {
            const auto i = static_cast<std::size_t>(robots[q].id);
            concerned[q] = !settled_[i] || settledCell_[i] != robots[q].cell;
        }
        for (std::size_t j = 0; j < open.size(); ++j)
            if (openBefore_.count(open[j].id) == 0)
            {
                std::vector<std::pair<double, std::size_t>> ranked;
                for (const std::size_t q : free)
                    ranked.emplace_back(arrival(j, robots[q]), q);
                nearest(ranked, k, concerned);
            }
        for (const Task &t : open)
            openBefore_.insert(t.id);
        std::vector<std::size_t> asking;
        for (const std::size_t q : free)
            if (concerned[q])
            {
                asking.push_back(q);
                const auto i = static_cast<std::size_t>(robots[q].id);
                settled_[i] = 1;  // until the allocation gives it a task
                settledCell_[i] = robots[q].cell;
            }
        if (asking.empty())
            return false;
        std::vector<char> taskChosen(open.size(), 0);
        for (const std::size_t q : asking)
        {
            std::vector<std::pair<double, std::size_t>> ranked;
            for (std::size_t j = 0; j < open.size(); ++j)
                ranked.emplace_back(arrival(j, robots[q]), j);
            nearest(ranked, k, taskChosen);
        }
        std::vector<char> robotChosen(robots.size(), 0);
        for (std::size_t j = 0; j < open.size(); ++j)
            if (taskChosen[j])
            {
                std::vector<std::pair<double, std::size_t>> ranked;
                for (std::size_t q = 0; q < robots.size(); ++q)
                    ranked.emplace_back(arrival(j, robots[q]), q);
                nearest(ranked, k, robotChosen);
            }
        std::vector<allocation::RobotStart> robotSubset;
        for (std::size_t q = 0; q < robots.size(); ++q)
            if (robotChosen[q])
                robotSubset.push_back(robots[q]);
        std::vector<Task> taskSubset;
        for (std::size_t j = 0; j < open.size(); ++j)
            if (taskChosen[j])
                taskSubset.push_back(open[j]);
        robots = std::move(robotSubset);
        open = std::move(taskSubset);
        return true;
    }

    Cell CoordinatedPolicy::parkingCell(const Cell &from, const std::vector<char> &taken) const
    {
        // Breadth-first from the robot: the nearest free cell of a region that holds several robots (open
        // areas, junction-free tiles), so that parked robots block no aisle.
        const OccupancyGrid &g = world_->planning;
        std::vector<int> seen(static_cast<std::size_t>(g.cellCount()), 0);
        std::vector<Cell> queue{from};
        seen[static_cast<std::size_t>(g.index(from))] = 1;
        Cell nbrs[4];
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            const Cell c = queue[head];
            const bool free = head == 0 || !taken[static_cast<std::size_t>(g.index(c))];
            if (free && regions_->region(regions_->regionOf(c)).capacity > 1)
                return c;
            const int n = g.freeNeighbours(c, nbrs);
            for (int k = 0; k < n; ++k)
                if (!seen[static_cast<std::size_t>(g.index(nbrs[k]))]++)
                    queue.push_back(nbrs[k]);
        }
        return from;
    }

    bool CoordinatedPolicy::planJointly(const std::vector<Goal> &goals, std::vector<std::vector<Cell>> &routes,
                                        std::vector<std::vector<int>> &steps)
    {
        source_.planner = plannerName_;
        source_.fallback.clear();
        planners::MapfProblem problem;
        problem.grid = world_->planning;
        for (const Goal &g : goals)
        {
            problem.starts.push_back(g.start);
            problem.goals.push_back(g.goal);
        }
        const planners::InstanceVerdict verdict = planners::checkInstance(problem.grid, problem.starts, problem.goals);
        if (verdict.kind != planners::InstanceVerdict::Plausible)
        {
            source_.fallback = "invalid instance: " + verdict.reason;
            return false;
        }
        const planners::MapfOmplProblem ompl = planners::makeOmplProblem(problem, planners::PlannerSpace::Joint);
        const ompl::base::PlannerPtr planner = planners::PlannerRegistry::instance().create(plannerName_, ompl.si);
        planners::applyPlannerParams(*planner, plannerParams_);
        auto pmcbs = std::dynamic_pointer_cast<planners::PMCBS>(planner);
        if (pmcbs)
        {
            // PM-CBS plans the tasks: robots leave their goals after the service, priorities by deadline/utility.
            std::vector<planners::PmcbsSchedule> schedules;
            for (const Goal &g : goals)
                schedules.push_back({0, std::max(1, g.holdSteps), g.deadline, g.utility});
            pmcbs->setSchedules(std::move(schedules));
            pmcbs->setHoldGoalForever(false);
        }
        planner->setProblemDefinition(ompl.pdef);
        planner->setup();
        EventBudget budget(budget_, work_);
        const ompl::base::PlannerStatus status =
            planner->solve(ompl::base::PlannerTerminationCondition([&budget] { return budget.exhausted(); }));
        source_.wallClockStop = source_.wallClockStop || budget.wallClockStopped();
        if (status == ompl::base::PlannerStatus::TIMEOUT)
        {
            ++budgetOverruns_;
            std::ostringstream text;
            if (work_ > 0 && !source_.wallClockStop)
                text << "planner work budget (" << work_ << " checks)";
            else
                text << "planner timeout (" << std::fixed << std::setprecision(1) << budget_ << " s)";
            source_.fallback = text.str();
            return false;
        }
        if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
        {
            source_.fallback = "planner failure: " + statusName(status);
            if (pmcbs && !pmcbs->getLastRepair().ok && !pmcbs->getLastRepair().message.empty())
                source_.fallback += " (cell refinement: " + pmcbs->getLastRepair().message + ")";
            else if (pmcbs && !pmcbs->getLastResult().message.empty())
                source_.fallback += " (" + pmcbs->getLastResult().message + ")";
            else if (const auto joint = std::dynamic_pointer_cast<planners::JointPlanner>(planner);
                     joint && !joint->failureReason().empty())
                source_.fallback += " (" + joint->failureReason() + ")";
            return false;
        }
        std::vector<std::vector<Cell>> paths(goals.size());
        std::vector<std::vector<int>> times(goals.size());
        if (pmcbs)
        {
            const planners::PmcbsResult &result = pmcbs->getLastResult();
            std::vector<int> hold;
            for (std::size_t i = 0; i < goals.size(); ++i)
            {
                for (const auto &tc : result.plans[i].cells)
                {
                    paths[i].push_back(tc.cell);
                    times[i].push_back(tc.t);
                }
                hold.push_back(goals[i].holdSteps);
            }
            if (cellsMeet(paths, hold))
            {
                source_.fallback = "invalid plan: PMCBS cell paths meet";
                return false;
            }
            if (pmcbs->getLastRepair().robotsRefined > 0)
            {
                ++cellRepairs_;
                source_.fallback = "cell repair: " + std::to_string(pmcbs->getLastRepair().robotsRefined) +
                                   " robots re-timed in their region corridors";
            }
            for (std::size_t i = 0; i < goals.size() && i < regionPaths_.size(); ++i)
            {
                std::vector<int> regionPath;
                for (const auto &visit : result.plans[i].regions)
                    regionPath.push_back(visit.region);
                if (regionPath.size() > 1)
                    regionPaths_[i].push_back(std::move(regionPath));
            }
            plannedRegions_ = pmcbs->getRegionGraph();
        }
        else
        {
            const auto *path = dynamic_cast<const ompl::geometric::PathGeometric *>(ompl.pdef->getSolutionPath().get());
            if (path == nullptr)
            {
                source_.fallback = "planner failure: " + plannerName_ + " added no geometric path";
                return false;
            }
            paths = planners::decodePath(*path);
            const std::string problemText = planners::checkPlan(problem, paths);
            if (!problemText.empty())
            {
                source_.fallback = "invalid plan: " + problemText;
                return false;
            }
            for (std::size_t i = 0; i < goals.size(); ++i)
                for (std::size_t t = 0; t < paths[i].size(); ++t)
                    times[i].push_back(static_cast<int>(t));
        }
        for (std::size_t i = 0; i < goals.size(); ++i)
            compress(goals[i].start, paths[i], times[i], routes[i], steps[i]);
        return true;
    }

    void CoordinatedPolicy::planIndependently(const std::vector<Goal> &goals, std::vector<std::vector<Cell>> &routes,
                                              std::vector<std::vector<int>> &steps)
    {
        ++fallbacks_;
        source_.planner = kIndependentPlanner;
        for (std::size_t i = 0; i < goals.size(); ++i)
        {
            planners::MapfProblem single;
            single.grid = world_->planning;
            single.starts = {goals[i].start};
            single.goals = {goals[i].goal};
            const auto ompl = planners::makeOmplProblem(single, planners::PlannerSpace::Grid);
            const ompl::base::PlannerPtr planner =
                planners::PlannerRegistry::instance().create(kIndependentPlanner, ompl.si);
            planner->setProblemDefinition(ompl.pdef);
            planner->setup();
            std::vector<Cell> cells{goals[i].start};  // no path (unreachable goal): the robot stays
            if (planner->solve(ompl::base::timedPlannerTerminationCondition(kPlanningTimeLimit)) ==
                ompl::base::PlannerStatus::EXACT_SOLUTION)
            {
                const auto *path =
                    dynamic_cast<const ompl::geometric::PathGeometric *>(ompl.pdef->getSolutionPath().get());
                if (path != nullptr)
                    cells = planners::decodePath(*path).at(0);
            }
            std::vector<int> times(cells.size());
            for (std::size_t t = 0; t < times.size(); ++t)
                times[t] = static_cast<int>(t);
            compress(goals[i].start, cells, times, routes[i], steps[i]);
        }
    }

    std::vector<std::optional<RobotPlan>> CoordinatedPolicy::plan(const Snapshot &snap)
    {
        if (scope_ == ReplanScope::Changed)
            return planChanged(snap);
        source_ = PlanSource();
        std::vector<std::optional<Cell>> leaving;
        const std::vector<Cell> starts = committedStarts(snap, leaving);
        const std::vector<Goal> goals = chooseGoals(snap, starts);
        const std::size_t n = goals.size();
        std::vector<std::vector<Cell>> routes(n);
        std::vector<std::vector<int>> steps(n);
        if (!planJointly(goals, routes, steps))
            planIndependently(goals, routes, steps);

        std::vector<std::optional<RobotPlan>> out(n);
        std::vector<int> started(n, 0);
        offset_.assign(n, 0);
        const double v = world_->scenario.limits.nominalSpeed;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (snap.robots[i].activity == RobotActivity::Serving)
            {
                routes[i].assign(1, goals[i].start);  // it stays until its service ends
                steps[i].assign(1, 0);
                continue;
            }
            if (leaving[i])
            {
                // The move under way stays: the route starts with the cell being left, ordered before any visit.
                routes[i].insert(routes[i].begin(), *leaving[i]);
                steps[i].insert(steps[i].begin(), -1);
                started[i] = 1;
                offset_[i] = 1;
            }
            RobotPlan p;
            p.task = goals[i].park ? -1 : goals[i].task;
            p.cells = routes[i];
            // Waypoint 0 is the centre of the cell the robot is committed to, then the route's cells; one planned
            // time per cell (the cell being left: one step before the plan).
            for (std::size_t k = 0; k < routes[i].size(); ++k)
            {
                if (k >= offset_[i])
                    p.waypoints.push_back(cellCentre(routes[i][k]));
                p.times.push_back(snap.time + steps[i][k] / v);
            }
            out[i] = std::move(p);
        }
        graph_.build(std::move(routes), steps, started);
        if (!graph_.acyclic())
            ++cyclicPlans_;
        return out;
    }

    std::vector<std::optional<RobotPlan>> CoordinatedPolicy::planChanged(const Snapshot &snap)
    {
        EventBudget budget(budget_, work_);
        const std::function<bool()> stop = [&budget] { return budget.exhausted(); };
        const std::size_t n = snap.robots.size();
        const double v = world_->scenario.limits.nominalSpeed;
        const int base = static_cast<int>(std::floor(snap.time * v + 1e-9));
        source_ = {"SIPP", ""};
        std::vector<std::optional<Cell>> leaving;
        const std::vector<Cell> starts = committedStarts(snap, leaving);
        const bool first = graph_.robotCount() != n;
        std::vector<char> changed(n, 1);
        std::vector<std::optional<Cell>> parked(n);
        for (std::size_t i = 0; i < n && !first; ++i)
        {
            const RobotView &view = snap.robots[i];
            const bool blocked = snap.reason == ReplanReason::Blocked && view.activity == RobotActivity::Waiting;
            changed[i] = mustPlan_[i] || starts[i] != graph_.committedCell(static_cast<int>(i)) ||
                         view.task != planTask_[i] || blocked;
            if (!changed[i] && view.task < 0)
                parked[i] = graph_.route(static_cast<int>(i)).back();
        }
        const std::vector<Goal> goals = chooseGoals(snap, starts, parked);
        for (std::size_t i = 0; i < n; ++i)
            if (goals[i].task != planTask_[i] && !(goals[i].park && planTask_[i] < 0))
                changed[i] = 1;  // a newly allocated task

        // The new graph orders the visits of every cell by 4 x planned step: a cell already left before every
        // cell being left, before every cell held, before every visit still to come (so a robot's cell is
        // entered only after it leaves it, whatever the timing); SIPP sees the kept plans timed from now.
        planners::SafeIntervalTable &table = *table_;
        table.clear();
        std::vector<std::vector<Cell>> routes(n);
        std::vector<std::vector<int>> order(n), absolute(n);
        std::vector<int> started(n, 0), completed(n, 0);
        // A path whose last cell another reserved path already holds for good (a robot waiting in the cell a kept
        // plan ends in) is not reserved: the graph still orders the two robots there, SIPP just cannot see it.
        std::vector<planners::SafeInterval> spans;
        const auto reserve = [&](const planners::CellPath &path)
        {
            table.intervals(path.back(), spans);
            if (!spans.empty() && spans.back().hi == planners::SafeInterval::kForever)
                table.reserve(path);
        };
        const auto keep = [&](std::size_t i)
        {
            const int r = static_cast<int>(i);
            routes[i] = graph_.route(r);
            const std::size_t s = graph_.started(r);
            started[i] = static_cast<int>(s);
            completed[i] = static_cast<int>(graph_.completed(r));
            absolute[i] = absoluteSteps_[i];
            order[i].assign(routes[i].size(), 0);
            planners::CellPath path;
            for (std::size_t k = 0; k < routes[i].size(); ++k)
            {
                if (k < s)
                    order[i][k] =
                        k + 1 == s && graph_.inFlight(r) ? 4 * base - 2 : 4 * std::min(absolute[i][k], base) - 3;
                else if (k == s)
                {
                    absolute[i][k] = base;
                    order[i][k] = 4 * base - 1;
                }
                else
                {
                    // A robot behind its plan: its later cells are re-timed from now.
                    absolute[i][k] = std::max(absolute[i][k], absolute[i][k - 1] + 1);
                    order[i][k] = 4 * absolute[i][k];
                }
                if (k >= s)
                    while (static_cast<int>(path.size()) <= absolute[i][k] - base)
                        path.push_back(gridGraph_->index(routes[i][k]));
            }
            reserve(path);
        };
        std::vector<std::optional<RobotPlan>> out(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (snap.robots[i].activity == RobotActivity::Serving)
                planTask_[i] = snap.robots[i].task;
            if (changed[i] && snap.robots[i].activity != RobotActivity::Serving)
                continue;
            if (!first)
                keep(i);
            else
            {
                // A robot serving at the first plan holds its task cell.
                routes[i] = {goals[i].start};
                order[i] = {4 * base - 1};
                absolute[i] = {base};
                reserve({gridGraph_->index(goals[i].start)});
            }
        }

        // The changed robots, one after another: committed tasks by deadline, then new tasks, then parking.
        std::vector<std::size_t> queue;
        for (std::size_t i = 0; i < n; ++i)
            if (changed[i] && snap.robots[i].activity != RobotActivity::Serving)
                queue.push_back(i);
        const auto rank = [&](std::size_t i)
        {
            const Goal &g = goals[i];
            const int kind = g.park ? 2 : (snap.robots[i].task == g.task ? 0 : 1);
            return std::make_tuple(kind, g.park ? 0.0 : g.deadline, i);
        };
        std::sort(queue.begin(), queue.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
        int notPlanned = 0, noPath = 0;
        offset_.resize(n, 0);
        mustPlan_.assign(n, 0);
        for (const std::size_t i : queue)
        {
            const Goal &g = goals[i];
            const int r = static_cast<int>(i);
            planners::SpaceTimeResult found;
            // The first robot of the queue is planned to the end of its search (SIPP on a finite graph of safe
            // intervals), whatever the budget, so every event makes progress; the rest wait for the next event
            // when the budget is gone.
            const bool firstOfEvent = i == queue.front();
            const bool inTime = firstOfEvent || !stop();
            if (inTime)
            {
                planners::SippQuery query;
                query.start = gridGraph_->index(g.start);
                query.goal = gridGraph_->index(g.goal);
                // The travel cache's field of the goal (BFS is symmetric on the 4-connected grid): the same
                // row-major cell indices as the grid graph's, and -1 where unreachable.
                query.distances = &world_->travel->from(g.goal).values();
                query.reservations = &table;
                found = planners::sipp(*gridGraph_, query,
                                       firstOfEvent ? std::function<bool()>() : stop);  // empty: no limit
            }
            const bool outOfBudget = !inTime || found.stopped;
            reservedTask_[i] = outOfBudget && g.task >= 0 && g.task != snap.robots[i].task ? g.task : -1;
            if (outOfBudget)
            {
                ++notPlanned;
                mustPlan_[i] = 1;
                if (!first && starts[i] == graph_.committedCell(r) && snap.robots[i].task == planTask_[i])
                {
                    keep(i);  // its plan and its progress stay until the next event
                    continue;
                }
            }
            else if (!found.found)
            {
                ++noPath;
                mustPlan_[i] = 1;
            }
            // A robot without a path waits in its cell without a task.
            if (!found.found)
                found.path = {gridGraph_->index(g.start)};
            std::vector<Cell> cells;
            std::vector<int> times;
            for (std::size_t t = 0; t < found.path.size(); ++t)
            {
                cells.push_back(gridGraph_->cell(found.path[t]));
                times.push_back(static_cast<int>(t));
            }
            reserve(found.path);
            std::vector<int> steps;
            compress(g.start, cells, times, routes[i], steps);
            started[i] = 0;
            completed[i] = 0;
            offset_[i] = 0;
            if (leaving[i])
            {
                routes[i].insert(routes[i].begin(), *leaving[i]);
                steps.insert(steps.begin(), -1);
                started[i] = 1;
                offset_[i] = 1;
            }
            RobotPlan p;
            p.task = found.found && !g.park ? g.task : -1;
            p.cells = routes[i];
            for (std::size_t k = 0; k < routes[i].size(); ++k)
            {
                absolute[i].push_back(base + steps[k]);
                order[i].push_back(steps[k] < 0 ? 4 * base - 2 : 4 * (base + steps[k]) - (steps[k] == 0 ? 1 : 0));
                if (k >= offset_[i])
                    p.waypoints.push_back(cellCentre(routes[i][k]));
                p.times.push_back(snap.time + steps[k] / v);
            }
            planTask_[i] = p.task;
            out[i] = std::move(p);
        }
        unplanned_ += noPath;
        source_.wallClockStop = source_.wallClockStop || budget.wallClockStopped();
        if (notPlanned > 0)
        {
            ++budgetOverruns_;
            std::ostringstream text;
            if (work_ > 0 && !source_.wallClockStop)
                text << "planning work budget (" << work_ << " checks): ";
            else
                text << "planning budget (" << std::fixed << std::setprecision(2) << budget_ << " s): ";
            text << notPlanned << " robots kept their plans or waited";
            source_.fallback = text.str();
            source_.unfinished = true;  // the episode asks again at the next step
        }
        if (noPath > 0)
            source_.fallback += std::string(source_.fallback.empty() ? "" : "; ") +
                                "no path: " + std::to_string(noPath) + " robots wait without a task";
        graph_.build(std::move(routes), order, started, completed);
        absoluteSteps_ = std::move(absolute);
        if (!graph_.acyclic())
            ++cyclicPlans_;
        return out;
    }

    bool CoordinatedPolicy::mayProceed(int robot, std::size_t index, const Snapshot &)
    {
        if (static_cast<std::size_t>(robot) >= graph_.robotCount())
            return true;  // no plan of this policy yet
        const std::size_t k = index + offset_[static_cast<std::size_t>(robot)];
        return k == 0 || graph_.tryStart(robot, k - 1);  // k = 0: the centre of the cell it holds
    }

    void CoordinatedPolicy::reached(int robot, std::size_t index)
    {
        if (static_cast<std::size_t>(robot) >= graph_.robotCount())
            return;
        const std::size_t k = index + offset_[static_cast<std::size_t>(robot)];
        if (k > 0 && k - 1 < graph_.started(robot))
            graph_.complete(robot, k - 1);
    }
}  // namespace fleet
