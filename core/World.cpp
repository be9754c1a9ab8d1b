#include "core/World.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/Inflation.h"
#include "core/Random.h"
#include "core/io/MapIO.h"

namespace fleet
{
    namespace
    {
        std::string cellText(const Cell &c)
        {
            return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
        }

        /** Free cells of \e grid in the component \e label (all components when label < 0). */
        std::vector<Cell> cellsOf(const OccupancyGrid &grid, const std::vector<int> &labels, int label)
        {
            std::vector<Cell> out;
            for (int i = 0; i < grid.cellCount(); ++i)
                if (labels[static_cast<std::size_t>(i)] >= 0 &&
                    (label < 0 || labels[static_cast<std::size_t>(i)] == label))
                    out.push_back(grid.cellAt(i));
            return out;
        }

        int largestComponent(const std::vector<int> &labels, int count)
        {
            std::vector<int> size(static_cast<std::size_t>(count), 0);
            for (int l : labels)
                if (l >= 0)
                    ++size[static_cast<std::size_t>(l)];
            return static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
        }

        /** "file:line: robots.starts[i]" (or "file: ..." for a scenario built in code). */
        std::string startField(const World &w, std::size_t i)
        {
            return i < w.scenario.startFields.size() ? w.scenario.startFields[i]
                                                     : w.scenario.source + ": robots.starts[" + std::to_string(i) + "]";
        }

        void checkStarts(const World &w)
        {
            for (std::size_t i = 0; i < w.starts.size(); ++i)
            {
                const Cell c = cellOf({w.starts[i].x, w.starts[i].y});
                const std::string field = startField(w, i);
                if (!w.planning.inBounds(c))
                    throw InputError(field, "start " + cellText(c) + " is outside the map");
                if (w.planning.blocked(c))
                    throw InputError(field, "start " + cellText(c) + " is inside an obstacle of the inflated grid");
                for (std::size_t k = 0; k < i; ++k)
                    if (std::hypot(w.starts[i].x - w.starts[k].x, w.starts[i].y - w.starts[k].y) <
                        w.scenario.limits.deltaMin)
                        throw InputError(
                            field, "start is closer than limits.delta_min to robots.starts[" + std::to_string(k) + "]");
            }
        }

        /** Every given start must reach at least one task. */
        void checkStartsReachTasks(const World &w)
        {
            for (std::size_t i = 0; i < w.starts.size() && !w.tasks.empty(); ++i)
            {
                const Cell c = cellOf({w.starts[i].x, w.starts[i].y});
                const bool any = std::any_of(w.tasks.begin(), w.tasks.end(),
                                             [&](const Task &t) { return w.travel->from(c).reachable(t.cell); });
                if (!any)
                    throw InputError(startField(w, i), "no task can be reached from start " + cellText(c));
            }
        }

        std::vector<Pose> drawStarts(const World &w, const std::vector<int> &labels, int components,
                                     std::mt19937_64 &rng)
        {
            std::vector<Cell> pool = cellsOf(w.planning, labels, largestComponent(labels, components));
            if (w.spawnZone)
            {
                std::vector<Cell> inZone;
                for (const Cell &c : pool)
                    if (w.spawnZone->contains(c))
                        inZone.push_back(c);
                pool = inZone;
            }
            std::vector<Pose> starts;
            const double sep = w.scenario.limits.deltaMin;
            while (static_cast<int>(starts.size()) < w.scenario.robotCount && !pool.empty())
            {
                const int k = uniformInt(rng, 0, static_cast<int>(pool.size()) - 1);
                const Vec2 p = cellCentre(pool[static_cast<std::size_t>(k)]);
                pool.erase(pool.begin() + k);
                const bool clear = std::all_of(starts.begin(), starts.end(),
                                               [&](const Pose &s) { return std::hypot(s.x - p.x, s.y - p.y) >= sep; });
                if (clear)
                    starts.push_back({p.x, p.y, uniform(rng, -M_PI, M_PI)});
            }
            if (static_cast<int>(starts.size()) < w.scenario.robotCount)
                throw InputError(w.scenario.source + ": robots.count",
                                 std::to_string(w.scenario.robotCount) + " robots do not fit " +
                                     (w.spawnZone ? "the spawn zone" : "the free space") + " (room for " +
                                     std::to_string(starts.size()) + ")");
            return starts;
        }

        /** The earliest time some robot can reach \e c from its start, or nullopt if none can. */
        std::optional<double> earliestArrival(const World &w, const Cell &c)
        {
            std::optional<double> best;
            for (const Pose &s : w.starts)
                if (auto t = w.travel->seconds(cellOf({s.x, s.y}), c))
                    best = best ? std::min(*best, *t) : *t;
            return best;
        }

        void checkTasks(const World &w)
        {
            for (std::size_t i = 0; i < w.tasks.size(); ++i)
            {
                const Task &t = w.tasks[i];
                const std::string field = i < w.scenario.taskFields.size()
                                              ? w.scenario.taskFields[i]
                                              : w.scenario.source + ": tasks.list[" + std::to_string(i) + "].location";
                if (!w.planning.inBounds(t.cell))
                    throw InputError(
                        field, "task " + std::to_string(t.id) + " at " + cellText(t.cell) + " is outside the map");
                if (w.planning.blocked(t.cell))
                    throw InputError(field, "task " + std::to_string(t.id) + " at " + cellText(t.cell) +
                                                " is inside an obstacle of the inflated grid");
                if (!earliestArrival(w, t.cell))
                    throw InputError(field, "task " + std::to_string(t.id) + " at " + cellText(t.cell) +
                                                " cannot be reached by any robot");
            }
        }

        /** The cells generated tasks may lie on: free, reachable from some start, not a start cell, outside the
            spawn zone when asked, and inside one of \e zones when any are given. */
        std::vector<Cell> taskCells(const World &w, const std::vector<int> &labels, const std::vector<TaskZone> &zones)
        {
            const TaskGeneratorParams &g = w.scenario.taskGenerator;
            std::vector<Cell> pool;
            for (const Cell &c : cellsOf(w.planning, labels, -1))
            {
                const bool spawn = w.spawnZone && g.avoidSpawnZone && w.spawnZone->contains(c);
                const bool inZone = zones.empty() || std::any_of(zones.begin(), zones.end(),
                                                                 [&](const TaskZone &z) {
                                                                     return std::any_of(z.rects.begin(), z.rects.end(),
                                                                                        [&](const CellRect &r)
                                                                                        { return r.contains(c); });
                                                                 });
                if (spawn || !inZone)
                    continue;
                const bool occupied = std::any_of(w.starts.begin(), w.starts.end(),
                                                  [&](const Pose &s) {
                                                      return cellOf({s.x, s.y}) == c;
                                                  });
                if (!occupied && earliestArrival(w, c))
                    pool.push_back(c);
            }
            return pool;
        }

        /** Duration, utility, success and deadline of a task released at \e t.release on \e t.cell (§III-J's
            generator: the deadline is the earliest finish some robot can reach from its start plus a slack). */
        void drawTaskValues(const World &w, Task &t, std::mt19937_64 &rng)
        {
            const TaskGeneratorParams &g = w.scenario.taskGenerator;
            t.duration = uniform(rng, g.durationMin, g.durationMax);
            t.utility = uniform(rng, g.utilityMin, g.utilityMax);
            t.success = uniform(rng, g.successMin, g.successMax);
            const double finish = std::max(t.release, *earliestArrival(w, t.cell)) + t.duration;
            t.deadline = finish + uniform(rng, g.slackMin, g.slackMax);
        }

        std::vector<Task> drawTasks(const World &w, const std::vector<int> &labels, std::mt19937_64 &rng)
        {
            const TaskGeneratorParams &g = w.scenario.taskGenerator;
            std::vector<Cell> pool = taskCells(w, labels, {});
            if (static_cast<int>(pool.size()) < g.count)
                throw InputError(w.scenario.source + ": tasks.count",
                                 std::to_string(g.count) + " tasks need distinct reachable free cells; the map has " +
                                     std::to_string(pool.size()));
            std::vector<Task> tasks;
            for (int j = 0; j < g.count; ++j)
            {
                const int k = uniformInt(rng, 0, static_cast<int>(pool.size()) - 1);
                Task t;
                t.id = j;
                t.cell = pool[static_cast<std::size_t>(k)];
                pool.erase(pool.begin() + k);
                t.release = uniform(rng, g.releaseMin, g.releaseMax);
                drawTaskValues(w, t, rng);
                tasks.push_back(t);
            }
            return tasks;
        }

        /** Most tasks a stream may generate (a larger rate x horizon is an input error, not an exhausted memory). */
        constexpr std::size_t kMaxStreamTasks = 2000000;

        /** The tasks of a stream: release times from the Poisson process (exponential gaps of mean 1 / rate) or
            the given list, each with a location drawn uniformly (with replacement) from the stream's cells and
            values as drawTasks() draws them. */
        std::vector<Task> drawStreamTasks(const World &w, const std::vector<int> &labels, std::mt19937_64 &rng)
        {
            const TaskStream &st = w.scenario.stream;
            const std::vector<Cell> pool = taskCells(w, labels, st.zones);
            if (pool.empty())
                throw InputError(w.scenario.source + (st.zones.empty() ? ": tasks.stream" : ": tasks.stream.zones"),
                                 "no free cell reachable by a robot to draw task locations from");
            std::vector<Task> tasks;
            double release = 0.0;
            for (std::size_t k = 0;; ++k)
            {
                if (st.rate > 0)
                {
                    release += -std::log(1.0 - uniform(rng, 0.0, 1.0)) / st.rate;
                    if (release >= st.horizon)
                        break;
                }
                else if (k < st.releaseTimes.size())
                    release = st.releaseTimes[k];
                else
                    break;
                if (tasks.size() == kMaxStreamTasks)
                    throw InputError(w.scenario.source + ": tasks.stream.arrivals",
                                     "more than " + std::to_string(kMaxStreamTasks) + " tasks in the horizon");
                Task t;
                t.id = static_cast<int>(k);
                t.release = release;
                t.cell = pool[static_cast<std::size_t>(uniformInt(rng, 0, static_cast<int>(pool.size()) - 1))];
                drawTaskValues(w, t, rng);
                tasks.push_back(t);
            }
            return tasks;
        }

        /** The robot starts of a League of Robot Runners problem: its first robotCount agents, at their cell
            centres, facing +x. */
        std::vector<Pose> lorrStarts(const World &w)
        {
            const LorrProblem &p = *w.scenario.map.lorr;
            if (static_cast<std::size_t>(w.scenario.robotCount) > p.agents.size())
                throw InputError(w.scenario.source + ": robots.count", std::to_string(w.scenario.robotCount) +
                                                                           " robots, but the League of Robot Runners "
                                                                           "problem lists " +
                                                                           std::to_string(p.agents.size()) + " agents");
            std::vector<Pose> starts;
            for (int i = 0; i < w.scenario.robotCount; ++i)
            {
                const int index = p.agents[static_cast<std::size_t>(i)];
                const std::string field = p.source + ": agentFile: agent " + std::to_string(i);
                if (index >= w.grid.cellCount())
                    throw InputError(field, "cell index " + std::to_string(index) + " is outside the " +
                                                std::to_string(w.grid.width()) + " x " +
                                                std::to_string(w.grid.height()) + " map");
                const Cell c = lorrCell(index, w.grid.width());
                if (w.planning.blocked(c))
                    throw InputError(field, "start " + cellText(c) + " is inside an obstacle of the inflated grid");
                const Vec2 centre = cellCentre(c);
                starts.push_back({centre.x, centre.y, 0.0});
            }
            return starts;
        }

        /** The tasks of a League of Robot Runners problem in file order, one per errand (a task of several errands
            becomes consecutive tasks). Each is available from the start (it is revealed by the pool rule), has a
            duration, utility and success probability drawn from the scenario's ranges, and a deadline after the
            episode's end: unfinished ones stay open. */
        std::vector<Task> lorrTasks(const World &w, std::mt19937_64 &rng)
        {
            const LorrProblem &p = *w.scenario.map.lorr;
            const TaskGeneratorParams &g = w.scenario.taskGenerator;
            std::vector<Task> tasks;
            for (std::size_t k = 0; k < p.tasks.size(); ++k)
                for (const int index : p.tasks[k])
                {
                    const std::string field = p.source + ": taskFile: task " + std::to_string(k);
                    if (index >= w.grid.cellCount())
                        throw InputError(field, "cell index " + std::to_string(index) + " is outside the " +
                                                    std::to_string(w.grid.width()) + " x " +
                                                    std::to_string(w.grid.height()) + " map");
                    Task t;
                    t.id = static_cast<int>(tasks.size());
                    t.cell = lorrCell(index, w.grid.width());
                    if (w.planning.blocked(t.cell))
                        throw InputError(field,
                                         "cell " + cellText(t.cell) + " is inside an obstacle of the inflated grid");
                    if (!earliestArrival(w, t.cell))
                        throw InputError(field, "cell " + cellText(t.cell) + " cannot be reached by any robot");
                    t.duration = uniform(rng, g.durationMin, g.durationMax);
                    t.utility = uniform(rng, g.utilityMin, g.utilityMax);
                    t.success = uniform(rng, g.successMin, g.successMax);
                    t.deadline = w.scenario.stream.horizon + t.duration + 1.0;
                    tasks.push_back(t);
                }
            return tasks;
        }
    }  // namespace

    Cell nearestFreeCell(const OccupancyGrid &grid, const Vec2 &p)
    {
        const Cell own = cellOf(p);
        if (grid.free(own))
            return own;
        Cell best = own;
        double bestD = std::numeric_limits<double>::infinity();
        const int maxR = std::max(grid.width(), grid.height());
        for (int r = 1; r <= maxR && bestD > r - 1; ++r)  // rings of growing Chebyshev radius
            for (int y = own.y - r; y <= own.y + r; ++y)
                for (int x = own.x - r; x <= own.x + r; ++x)
                {
                    if (std::max(std::abs(x - own.x), std::abs(y - own.y)) != r || grid.blocked(x, y))
                        continue;
                    const double d = std::hypot(x + 0.5 - p.x, y + 0.5 - p.y);
                    if (d < bestD)
                    {
                        bestD = d;
                        best = {x, y};
                    }
                }
        return best;
    }

    int labelComponents(const OccupancyGrid &grid, std::vector<int> &labels)
    {
        labels.assign(static_cast<std::size_t>(grid.cellCount()), -1);
        int count = 0;
        std::vector<int> stack;
        int nbrs[4];
        for (int i = 0; i < grid.cellCount(); ++i)
        {
            if (grid.blocked(grid.cellAt(i)) || labels[static_cast<std::size_t>(i)] >= 0)
                continue;
            labels[static_cast<std::size_t>(i)] = count;
            stack.assign(1, i);
            while (!stack.empty())
            {
                const int cur = stack.back();
                stack.pop_back();
                const int n = grid.freeNeighbourIndices(cur, nbrs);
                for (int k = 0; k < n; ++k)
                {
                    const auto idx = static_cast<std::size_t>(nbrs[k]);
                    if (labels[idx] < 0)
                    {
                        labels[idx] = count;
                        stack.push_back(static_cast<int>(idx));
                    }
                }
            }
            ++count;
        }
        return count;
    }

    World buildWorld(const Scenario &scenario, std::uint64_t seed)
    {
        World w;
        w.scenario = scenario;
        w.seed = seed;
        if (scenario.map.file.empty())
        {
            Warehouse wh = generateWarehouse(scenario.map.generator);
            w.grid = std::move(wh.grid);
            w.spawnZone = wh.spawnZone;
        }
        else
            w.grid = readScenarioMap(scenario.map);
        w.planning = inflate(w.grid, scenario.limits.radius);
        if (w.planning.freeCount() == 0)
            throw InputError(scenario.source + ": limits.radius",
                             "inflating the map by this radius leaves no free cell");
        w.travel = std::make_unique<TravelTimes>(w.planning, scenario.limits.nominalSpeed);

        std::vector<int> labels;
        const int components = labelComponents(w.planning, labels);
        if (scenario.map.lorr)
        {
            w.starts = lorrStarts(w);
            checkStarts(w);
        }
        else if (!scenario.robotStarts.empty())
        {
            w.starts = scenario.robotStarts;
            checkStarts(w);
        }
        else
        {
            auto rng = makeRng(seed, RandomStream::Starts);
            w.starts = drawStarts(w, labels, components, rng);
        }
        if (scenario.map.lorr)
        {
            auto rng = makeRng(seed, RandomStream::Tasks);
            w.tasks = lorrTasks(w, rng);
            w.revealPool = scenario.map.lorr->revealPool(w.robotCount());
        }
        else if (scenario.stream.enabled)
        {
            auto rng = makeRng(seed, RandomStream::Tasks);
            w.tasks = drawStreamTasks(w, labels, rng);
        }
        else if (!scenario.tasks.empty())
        {
            w.tasks = scenario.tasks;
            checkTasks(w);
        }
        else
        {
            auto rng = makeRng(seed, RandomStream::Tasks);
            w.tasks = drawTasks(w, labels, rng);
        }
        if (!scenario.robotStarts.empty())
            checkStartsReachTasks(w);
        return w;
    }
}  // namespace fleet
