/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/GridSearch.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <queue>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            struct OpenEntry
            {
                double f;
                int g;
                std::uint64_t order;
                int cell;
                bool operator>(const OpenEntry &o) const
                {
                    if (f != o.f)
                        return f > o.f;
                    if (g != o.g)
                        return g < o.g;  // deeper first: fewer re-expansions on ties
                    return order > o.order;
                }
            };

            int manhattan(const Cell &a, const Cell &b)
            {
                return std::abs(a.x - b.x) + std::abs(a.y - b.y);
            }
        }  // namespace

        GridSearchResult gridAStarSearch(const OccupancyGrid &grid, const Cell &start, const Cell &goal,
                                         const std::function<bool()> &stop, double weight)
        {
            GridSearchResult result;
            if (grid.blocked(start))
            {
                result.status = GridSearchStatus::InvalidStart;
                return result;
            }
            if (grid.blocked(goal))
            {
                result.status = GridSearchStatus::InvalidGoal;
                return result;
            }
            const auto n = static_cast<std::size_t>(grid.cellCount());
            std::vector<int> g(n, -1);
            std::vector<int> parent(n, -1);
            std::vector<char> closed(n, 0);
            std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
            std::uint64_t order = 0;
            const int s = grid.index(start);
            g[static_cast<std::size_t>(s)] = 0;
            open.push({weight * manhattan(start, goal), 0, order++, s});
            const int goalIndex = grid.index(goal);
            Cell nb[4];
            while (!open.empty())
            {
                const OpenEntry top = open.top();
                open.pop();
                const auto u = static_cast<std::size_t>(top.cell);
                if (closed[u])
                    continue;
                closed[u] = 1;
                ++result.expanded;
                if (top.cell == goalIndex)
                {
                    for (int c = top.cell; c != -1; c = parent[static_cast<std::size_t>(c)])
                        result.path.push_back(grid.cellAt(c));
                    std::reverse(result.path.begin(), result.path.end());
                    result.status = GridSearchStatus::Found;
                    return result;
                }
                if (stop && (result.expanded & 255) == 0 && stop())
                {
                    result.status = GridSearchStatus::Stopped;
                    return result;
                }
                const int count = grid.freeNeighbours(grid.cellAt(top.cell), nb);
                for (int k = 0; k < count; ++k)
                {
                    const auto v = static_cast<std::size_t>(grid.index(nb[k]));
                    const int gv = top.g + 1;
                    if (closed[v] || (g[v] != -1 && g[v] <= gv))
                        continue;
                    g[v] = gv;
                    parent[v] = top.cell;
                    open.push({gv + weight * manhattan(nb[k], goal), gv, order++, static_cast<int>(v)});
                }
            }
            result.status = GridSearchStatus::Unreachable;
            return result;
        }

        std::optional<std::vector<Cell>> gridAStar(const OccupancyGrid &grid, const Cell &start, const Cell &goal,
                                                   long *expanded)
        {
            GridSearchResult r = gridAStarSearch(grid, start, goal);
            if (expanded)
                *expanded = r.expanded;
            if (r.status != GridSearchStatus::Found)
                return std::nullopt;
            return std::move(r.path);
        }
    }  // namespace planners
}  // namespace fleet
