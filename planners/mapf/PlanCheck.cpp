/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/PlanCheck.h"

#include <algorithm>
#include <cstdlib>
#include <unordered_map>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            std::string cellText(const Cell &c)
            {
                return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
            }

            const Cell &at(const std::vector<Cell> &path, std::size_t t)
            {
                return path[std::min(t, path.size() - 1)];
            }

            std::string checkAgent(const MapfProblem &problem, std::size_t i, const std::vector<Cell> &path)
            {
                const std::string who = "agent " + std::to_string(i);
                if (path.empty())
                    return who + ": empty path";
                if (path.front() != problem.starts[i])
                    return who + ": does not start on its start " + cellText(problem.starts[i]);
                if (path.back() != problem.goals[i])
                    return who + ": does not end on its goal " + cellText(problem.goals[i]);
                for (std::size_t t = 0; t < path.size(); ++t)
                {
                    if (problem.grid.blocked(path[t]))
                        return who + ": blocked cell " + cellText(path[t]) + " at t = " + std::to_string(t);
                    if (t > 0 && std::abs(path[t].x - path[t - 1].x) + std::abs(path[t].y - path[t - 1].y) > 1)
                        return who + ": jump to " + cellText(path[t]) + " at t = " + std::to_string(t);
                }
                return "";
            }
        }  // namespace

        std::string checkPlan(const MapfProblem &problem, const std::vector<std::vector<Cell>> &paths, int window)
        {
            if (paths.size() != problem.agentCount())
                return "plan has " + std::to_string(paths.size()) + " paths for " +
                       std::to_string(problem.agentCount()) + " agents";
            std::size_t horizon = 0;
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                const std::string e = checkAgent(problem, i, paths[i]);
                if (!e.empty())
                    return e;
                horizon = std::max(horizon, paths[i].size());
            }
            const int w = problem.grid.width();
            if (window >= 0)
                horizon = std::min(horizon, static_cast<std::size_t>(window) + 1);
            for (std::size_t t = 0; t < horizon; ++t)
            {
                std::unordered_map<int, std::size_t> occupant;
                for (std::size_t i = 0; i < paths.size(); ++i)
                {
                    const Cell &c = at(paths[i], t);
                    const auto ins = occupant.emplace(c.y * w + c.x, i);
                    if (!ins.second)
                        return "agents " + std::to_string(ins.first->second) + " and " + std::to_string(i) +
                               " both at " + cellText(c) + " at t = " + std::to_string(t);
                }
                if (t + 1 >= horizon)
                    break;
                for (std::size_t i = 0; i < paths.size(); ++i)
                {
                    const Cell &from = at(paths[i], t);
                    const Cell &to = at(paths[i], t + 1);
                    if (from == to)
                        continue;
                    const auto it = occupant.find(to.y * w + to.x);  // who was at my target cell at t
                    if (it != occupant.end() && at(paths[it->second], t + 1) == from)
                        return "agents " + std::to_string(i) + " and " + std::to_string(it->second) + " swap " +
                               cellText(from) + " <-> " + cellText(to) + " at t = " + std::to_string(t);
                }
            }
            return "";
        }

        long sumOfCosts(const std::vector<std::vector<Cell>> &paths)
        {
            long s = 0;
            for (const auto &p : paths)
                s += static_cast<long>(p.empty() ? 0 : p.size() - 1);
            return s;
        }

        long makespan(const std::vector<std::vector<Cell>> &paths)
        {
            long m = 0;
            for (const auto &p : paths)
                m = std::max(m, static_cast<long>(p.empty() ? 0 : p.size() - 1));
            return m;
        }
    }  // namespace planners
}  // namespace fleet
