/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/cbs/Corridor.h"

#include <algorithm>
#include <cstdint>
#include <queue>
#include <tuple>
#include <unordered_set>

namespace fleet
{
    namespace planners
    {
        int Corridor::position(int cell) const
        {
            const auto it = std::find(cells.begin(), cells.end(), cell);
            return it == cells.end() ? -1 : static_cast<int>(it - cells.begin());
        }

        CorridorStretch Corridor::stretch(int from, int to) const
        {
            CorridorStretch s;
            s.from = from;
            s.to = to;
            s.end[0] = cells[static_cast<std::size_t>(from)];
            s.end[1] = cells[static_cast<std::size_t>(to)];
            s.inner[0] = cells[static_cast<std::size_t>(from) + 1];
            s.inner[1] = cells[static_cast<std::size_t>(to) - 1];
            return s;
        }

        bool findCorridor(const GridGraph &graph, int cell, Corridor &out)
        {
            if (graph.degree(cell) != 2)
                return false;
            std::vector<int> half[2];
            for (int side = 0; side < 2; ++side)
            {
                int previous = cell;
                int current = graph.neighbours(cell)[side];
                while (true)
                {
                    if (current == cell)
                        return false;  // a cycle of degree-2 cells
                    half[side].push_back(current);
                    if (graph.degree(current) != 2)
                        break;
                    const int *nb = graph.neighbours(current);
                    const int next = nb[0] == previous ? nb[1] : nb[0];
                    previous = current;
                    current = next;
                }
            }
            if (half[0].back() == half[1].back())
                return false;
            out.cells.assign(half[0].rbegin(), half[0].rend());
            out.cells.push_back(cell);
            out.cells.insert(out.cells.end(), half[1].begin(), half[1].end());
            return true;
        }

        const std::vector<int> &CorridorDistances::distances(int end)
        {
            auto it = distance_.find(end);
            if (it == distance_.end())
                it = distance_.emplace(end, graph_.distancesFrom(end)).first;
            return it->second;
        }

        int earliestArrival(const GridGraph &graph, int start, int target, const std::vector<int> &toTarget,
                            const AgentConstraints &constraints, long maxExpansions)
        {
            using Entry = std::tuple<int, int, int>;  // f, -t (deeper first), cell
            const int h0 = toTarget[static_cast<std::size_t>(start)];
            if (h0 < 0)
                return -1;
            // After the last constrained step nothing changes but barriers, which only forbid more.
            const int settled = constraints.maxTime() + 1;
            std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
            std::unordered_set<std::uint64_t> seen;
            auto key = [](int cell, int t) {
                return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) << 32) |
                       static_cast<std::uint32_t>(cell);
            };
            open.emplace(h0, 0, start);
            seen.insert(key(start, 0));
            long expanded = 0;
            while (!open.empty())
            {
                const auto [f, negT, cell] = open.top();
                open.pop();
                const int t = -negT;
                if (cell == target || t >= settled || ++expanded > maxExpansions)
                    return f;
                for (int k = -1; k < graph.degree(cell); ++k)
                {
                    const int next = k < 0 ? cell : graph.neighbours(cell)[k];
                    const int h = toTarget[static_cast<std::size_t>(next)];
                    if (h < 0 || constraints.vertexForbidden(next, t + 1) || constraints.edgeForbidden(cell, next, t) ||
                        !seen.insert(key(next, t + 1)).second)
                        continue;
                    open.emplace(t + 1 + h, -(t + 1), next);
                }
            }
            return -1;
        }

        int CorridorDistances::bypass(int end, int inner, int cell)
        {
            const auto key = std::make_pair(end, inner);
            auto it = bypass_.find(key);
            if (it == bypass_.end())
            {
                // Multi-source BFS from the end's outside neighbours in the graph without the end; standing on the
                // end itself counts as step 0.
                std::vector<int> d(static_cast<std::size_t>(graph_.cellCount()), -1);
                std::vector<int> queue;
                d[static_cast<std::size_t>(end)] = 0;
                for (int k = 0; k < graph_.degree(end); ++k)
                {
                    const int n = graph_.neighbours(end)[k];
                    if (n != inner)
                    {
                        d[static_cast<std::size_t>(n)] = 1;
                        queue.push_back(n);
                    }
                }
                for (std::size_t h = 0; h < queue.size(); ++h)
                {
                    const int u = queue[h];
                    for (int k = 0; k < graph_.degree(u); ++k)
                    {
                        const int v = graph_.neighbours(u)[k];
                        if (d[static_cast<std::size_t>(v)] < 0)
                        {
                            d[static_cast<std::size_t>(v)] = d[static_cast<std::size_t>(u)] + 1;
                            queue.push_back(v);
                        }
                    }
                }
                it = bypass_.emplace(key, std::move(d)).first;
            }
            return it->second[static_cast<std::size_t>(cell)];
        }
    }  // namespace planners
}  // namespace fleet
