#include "allocation/policies/FeasibleGreedyPolicy.h"

#include <algorithm>
#include <tuple>

#include "allocation/policies/GreedyPolicy.h"
#include "allocation/policies/Policy.h"
#include "planners/search/GridSearch.h"

namespace fleet
{
    namespace
    {
        /** One candidate assignment: path length first, then robot id, then task id. */
        struct Pair
        {
            int steps;
            std::size_t robot;
            std::size_t task;
            bool operator<(const Pair &o) const
            {
                return std::tie(steps, robot, task) < std::tie(o.steps, o.robot, o.task);
            }
        };

        /** True when a robot \e steps moves away at time \e now can serve \e task inside its window. */
        bool feasible(const Task &task, int steps, double now, double speed)
        {
            const double start = std::max(now + steps / speed, task.release);
            return start + task.duration <= task.deadline + 1e-9;
        }
    }  // namespace

    std::vector<std::optional<RobotPlan>> FeasibleGreedyPolicy::plan(const Snapshot &snap)
    {
        std::vector<std::optional<RobotPlan>> out(snap.robots.size());
        std::vector<Cell> here(snap.robots.size());
        std::vector<Pair> pairs;
        const double speed = world_->travel->nominalSpeed();
        for (std::size_t i = 0; i < snap.robots.size(); ++i)
        {
            const RobotView &r = snap.robots[i];
            if (r.task >= 0 || r.activity == RobotActivity::Serving)
                continue;
            here[i] = nearestFreeCell(world_->planning, {r.belief.mean.x(), r.belief.mean.y()});
            for (std::size_t j = 0; j < snap.tasks.size(); ++j)
            {
                if (snap.tasks[j] != TaskStatus::Open)
                    continue;
                const int steps = world_->travel->from(world_->tasks[j].cell).steps(here[i]);
                if (steps >= 0 && feasible(world_->tasks[j], steps, snap.time, speed))
                    pairs.push_back({steps, i, j});
            }
        }
        std::sort(pairs.begin(), pairs.end());
        std::vector<bool> robotTaken(snap.robots.size(), false), taskTaken(snap.tasks.size(), false);
        for (const Pair &p : pairs)
        {
            if (robotTaken[p.robot] || taskTaken[p.task])
                continue;
            auto path = planners::gridAStar(world_->planning, here[p.robot], world_->tasks[p.task].cell);
            if (!path)
                continue;
            robotTaken[p.robot] = taskTaken[p.task] = true;
            out[p.robot] = planAlongCells(*path, static_cast<int>(p.task));
        }
        return out;
    }

    FLEET_REGISTER_POLICY(greedy_feasible,
                          (PolicyInfo{"greedy-feasible",
                                      "greedy with feasibility and shared claims: shortest robot-task pairs first, "
                                      "only tasks the robot can still serve before their deadlines",
                                      {},
                                      {},
                                      [](const World &, const PolicyOptions &)
                                      { return std::make_unique<FeasibleGreedyPolicy>(); }}));
}  // namespace fleet
