#include "allocation/InstanceGenerator.h"

#include <cmath>
#include <cstdlib>
#include <random>
#include <set>

#include "core/Error.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            /** Uniform integer in [lo, hi] by rejection on the raw 64-bit output (portable across libraries). */
            int draw(std::mt19937_64 &rng, int lo, int hi)
            {
                const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
                const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
                std::uint64_t x;
                do
                    x = rng();
                while (x >= limit);
                return lo + static_cast<int>(x % span);
            }
        }  // namespace

        AllocationProblem generateInstance(const OccupancyGrid &grid, const TravelTimes &travel,
                                           const GeneratorOptions &o, TravelModel model)
        {
            if (o.robots < 1 || o.tasks < 0 || o.minDuration < 0 || o.maxDuration < o.minDuration || o.minSlack < 0 ||
                o.maxSlack < o.minSlack)
                throw InputError("generator", "bad options");
            // Cells of the component of the first free cell (row-major), so that every leg is finite.
            Cell seedCell{-1, -1};
            for (int i = 0; i < grid.cellCount() && seedCell.x < 0; ++i)
                if (grid.free(grid.cellAt(i)))
                    seedCell = grid.cellAt(i);
            if (seedCell.x < 0)
                throw InputError("generator", "the map has no free cell");
            const DistanceField &component = travel.from(seedCell);
            std::vector<Cell> cells;
            for (int i = 0; i < grid.cellCount(); ++i)
                if (component.reachable(grid.cellAt(i)))
                    cells.push_back(grid.cellAt(i));
            if (static_cast<int>(cells.size()) < o.robots + o.tasks)
                throw InputError("generator", "not enough free cells");

            std::mt19937_64 rng(o.seed);
            std::set<int> used;
            auto freshCell = [&]
            {
                int k;
                do
                    k = draw(rng, 0, static_cast<int>(cells.size()) - 1);
                while (!used.insert(k).second);
                return cells[static_cast<std::size_t>(k)];
            };
            const double horizon = o.horizon > 0.0 ? o.horizon : 60.0 * o.tasks / o.robots;
            std::vector<RobotStart> robots;
            for (int i = 0; i < o.robots; ++i)
                robots.push_back({i + 1, freshCell(), 0.0});
            std::vector<Task> tasks;
            for (int j = 0; j < o.tasks; ++j)
            {
                Task t;
                t.id = j + 1;
                t.cell = freshCell();
                t.release = draw(rng, 0, static_cast<int>(horizon));
                t.duration = draw(rng, o.minDuration, o.maxDuration);
                t.deadline = t.release + t.duration + draw(rng, o.minSlack, o.maxSlack);
                t.utility = draw(rng, 1, 5);
                t.success = draw(rng, 0, 2) == 0 ? 1.0 : draw(rng, 32, 63) / 64.0;
                tasks.push_back(t);
            }
            return AllocationProblem::fromTravelTimes(robots, tasks, travel, std::move(model));
        }

        AllocationProblem generateMixedInstance(const MixedOptions &o, TravelModel model)
        {
            if (o.robots < 1 || o.tasks < 0 || o.side < 1 || !(o.speed > 0.0))
                throw InputError("generator", "bad options");
            std::mt19937_64 rng(o.seed);
            auto freshCell = [&] { return Cell{draw(rng, 0, o.side - 1), draw(rng, 0, o.side - 1)}; };
            auto leg = [&](const Cell &a, const Cell &b)
            { return (std::abs(a.x - b.x) + std::abs(a.y - b.y)) / o.speed; };
            const double longest = 2.0 * (o.side - 1) / o.speed;  // the longest leg on the grid
            const int horizon = static_cast<int>(60.0 * o.tasks / o.robots);
            std::vector<RobotStart> robots;
            for (int i = 0; i < o.robots; ++i)
            {
                RobotStart r{i + 1, freshCell(), 0.0};
                if (draw(rng, 0, 3) == 0)
                    r.ready = draw(rng, horizon / 4, horizon);
                robots.push_back(r);
            }
            std::vector<Task> tasks;
            auto slack = [&](double lo, double hi)
            { return draw(rng, static_cast<int>(lo * longest), static_cast<int>(hi * longest)); };
            for (int j = 0; j < o.tasks; ++j)
            {
                Task t;
                t.id = j + 1;
                const int share = draw(rng, 0, 3);
                if (share == 0 && !tasks.empty())
                    t.cell = tasks[static_cast<std::size_t>(draw(rng, 0, j - 1))].cell;
                else if (share == 0)
                    t.cell = robots[static_cast<std::size_t>(draw(rng, 0, o.robots - 1))].cell;
                else
                    t.cell = freshCell();
                t.duration = draw(rng, 0, 4) == 0 ? 0 : draw(rng, 1, 10);
                t.utility = draw(rng, 1, 5);
                const int luck = draw(rng, 0, 5);
                t.success = luck == 0 ? 0.0 : luck == 1 ? 1.0 : draw(rng, 32, 63) / 64.0;
                const Task *previous = tasks.empty() ? nullptr : &tasks.back();
                int kind = draw(rng, 0, 4);
                if (!previous && kind >= 3)
                    kind = 0;
                t.release = draw(rng, 0, horizon);
                if (kind == 0)  // loose
                    t.deadline = t.release + t.duration + slack(2.0, 10.0);
                else if (kind == 1)  // medium
                    t.deadline = t.release + t.duration + slack(0.5, 2.0);
                else if (kind == 2)  // tight
                    t.deadline = t.release + t.duration + slack(0.0, 0.25);
                else if (kind == 3)  // chained: released once the previous task can be served and left
                {
                    t.release = previous->release + previous->duration + leg(previous->cell, t.cell);
                    t.deadline = t.release + t.duration + slack(0.0, 0.5);
                }
                else  // nested in the previous task's window (if it is long enough, else loose)
                {
                    const double room = previous->deadline - previous->release - t.duration;
                    if (room >= 0.0)
                    {
                        t.release = previous->release + draw(rng, 0, static_cast<int>(room));
                        t.deadline = t.release + t.duration +
                                     draw(rng, 0, static_cast<int>(previous->deadline - t.release - t.duration));
                    }
                    else
                        t.deadline = t.release + t.duration + slack(2.0, 10.0);
                }
                tasks.push_back(t);
            }
            std::vector<std::vector<double>> robotToTask(robots.size(), std::vector<double>(tasks.size()));
            std::vector<std::vector<double>> taskToTask(tasks.size(), std::vector<double>(tasks.size()));
            for (std::size_t i = 0; i < robots.size(); ++i)
                for (std::size_t j = 0; j < tasks.size(); ++j)
                    robotToTask[i][j] = leg(robots[i].cell, tasks[j].cell);
            for (std::size_t a = 0; a < tasks.size(); ++a)
                for (std::size_t b = 0; b < tasks.size(); ++b)
                    taskToTask[a][b] = leg(tasks[a].cell, tasks[b].cell);
            return AllocationProblem(std::move(robots), std::move(tasks), std::move(robotToTask), std::move(taskToTask),
                                     std::move(model));
        }
    }  // namespace allocation
}  // namespace fleet
