/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/MapfInstance.h"

#include <algorithm>
#include <map>
#include <set>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            std::string text(const Cell &c)
            {
                return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
            }

            /** Order of the cells along a component that is a simple path (every degree <= 2, no cycle), or an
                empty vector when the component of \e from is anything else. */
            std::vector<int> pathComponentOrder(const GridGraph &g, int from)
            {
                std::vector<int> comp = {from};
                std::set<int> seen = {from};
                long degreeSum = 0;
                for (std::size_t head = 0; head < comp.size(); ++head)
                {
                    const int u = comp[head];
                    if (g.degree(u) > 2)
                        return {};
                    degreeSum += g.degree(u);
                    for (int k = 0; k < g.degree(u); ++k)
                        if (seen.insert(g.neighbours(u)[k]).second)
                            comp.push_back(g.neighbours(u)[k]);
                }
                if (degreeSum / 2 != static_cast<long>(comp.size()) - 1)
                    return {};  // a cycle
                int end = from;
                for (int c : comp)
                    if (g.degree(c) <= 1)
                        end = c;
                std::vector<int> order = {end};
                int prev = -1;
                while (order.size() < comp.size())
                {
                    const int u = order.back();
                    int next = -1;
                    for (int k = 0; k < g.degree(u); ++k)
                        if (g.neighbours(u)[k] != prev)
                            next = g.neighbours(u)[k];
                    prev = u;
                    order.push_back(next);
                }
                return order;
            }

            /** Connected component of every free cell (one BFS per component), -1 for blocked cells. */
            std::vector<int> componentLabels(const GridGraph &g)
            {
                std::vector<int> label(static_cast<std::size_t>(g.cellCount()), -1);
                std::vector<int> queue;
                int next = 0;
                for (int c = 0; c < g.cellCount(); ++c)
                {
                    if (!g.free(c) || label[static_cast<std::size_t>(c)] >= 0)
                        continue;
                    label[static_cast<std::size_t>(c)] = next;
                    queue.assign(1, c);
                    for (std::size_t head = 0; head < queue.size(); ++head)
                        for (int k = 0; k < g.degree(queue[head]); ++k)
                        {
                            const int v = g.neighbours(queue[head])[k];
                            if (label[static_cast<std::size_t>(v)] < 0)
                            {
                                label[static_cast<std::size_t>(v)] = next;
                                queue.push_back(v);
                            }
                        }
                    ++next;
                }
                return label;
            }
        }  // namespace

        MapfInstance makeInstance(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                  const std::vector<Cell> &goals, const std::function<bool()> &stop)
        {
            MapfInstance inst;
            inst.graph = std::make_shared<GridGraph>(grid);
            for (const Cell &c : starts)
                inst.starts.push_back(grid.inBounds(c) ? grid.index(c) : -1);
            for (const Cell &c : goals)
            {
                if (stop && stop())
                    break;  // distanceToGoal is incomplete: the caller sees it
                inst.goals.push_back(grid.inBounds(c) ? grid.index(c) : -1);
                inst.distanceToGoal.push_back(inst.graph->distancesFrom(inst.goals.back()));
            }
            return inst;
        }

        InstanceVerdict checkInstance(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                      const std::vector<Cell> &goals, const std::function<bool()> &stop)
        {
            InstanceVerdict v;
            const InstanceVerdict stopped{InstanceVerdict::Stopped, "stopped before the instance was checked"};
            auto stopNow = [&stop] { return stop && stop(); };
            if (stopNow())
                return stopped;
            std::map<Cell, std::size_t> startOwner, goalOwner;
            for (std::size_t i = 0; i < starts.size(); ++i)
            {
                if (stopNow())
                    return stopped;
                const std::string who = "agent " + std::to_string(i);
                if (grid.blocked(starts[i]))
                    return {InstanceVerdict::InvalidStart, who + ": start " + text(starts[i]) + " is blocked"};
                if (!startOwner.emplace(starts[i], i).second)
                    return {InstanceVerdict::InvalidStart, who + " and agent " + std::to_string(startOwner[starts[i]]) +
                                                               " share the start " + text(starts[i])};
                if (grid.blocked(goals[i]))
                    return {InstanceVerdict::InvalidGoal, who + ": goal " + text(goals[i]) + " is blocked"};
                if (!goalOwner.emplace(goals[i], i).second)
                    return {InstanceVerdict::InvalidGoal, who + " and agent " + std::to_string(goalOwner[goals[i]]) +
                                                              " share the goal " + text(goals[i])};
            }
            const GridGraph graph(grid);
            std::map<int, std::vector<std::size_t>> byComponentStart;  // path components only
            std::map<int, std::vector<int>> orders;
            const std::vector<int> component = componentLabels(graph);
            if (stopNow())
                return stopped;
            for (std::size_t i = 0; i < starts.size(); ++i)
            {
                if (component[static_cast<std::size_t>(graph.index(starts[i]))] !=
                    component[static_cast<std::size_t>(graph.index(goals[i]))])
                    return {InstanceVerdict::InvalidGoal, "agent " + std::to_string(i) + ": goal " + text(goals[i]) +
                                                              " cannot be reached from its start " + text(starts[i])};
            }
            // Agents on a simple-path component keep their order along it.
            std::map<int, int> positionOf;  // cell -> index along its path component
            std::map<int, int> componentOf;
            for (std::size_t i = 0; i < starts.size(); ++i)
            {
                if (stopNow())
                    return stopped;
                const int s = graph.index(starts[i]);
                if (componentOf.count(s) == 0)
                {
                    const std::vector<int> order = pathComponentOrder(graph, s);
                    for (std::size_t k = 0; k < order.size(); ++k)
                    {
                        positionOf[order[k]] = static_cast<int>(k);
                        componentOf[order[k]] = order.front();
                    }
                    if (order.empty())
                        componentOf[s] = -1;
                }
                const int comp = componentOf[s];
                if (comp >= 0)
                    byComponentStart[comp].push_back(i);
            }
            for (auto &entry : byComponentStart)
            {
                auto agents = entry.second;
                std::sort(agents.begin(), agents.end(),
                          [&](std::size_t a, std::size_t b)
                          { return positionOf[graph.index(starts[a])] < positionOf[graph.index(starts[b])]; });
                for (std::size_t k = 1; k < agents.size(); ++k)
                    if (positionOf[graph.index(goals[agents[k - 1]])] > positionOf[graph.index(goals[agents[k]])])
                        return {InstanceVerdict::Unsolvable,
                                "agents " + std::to_string(agents[k - 1]) + " and " + std::to_string(agents[k]) +
                                    " would have to pass each other in a corridor without branches"};
            }
            return v;
        }
    }  // namespace planners
}  // namespace fleet
