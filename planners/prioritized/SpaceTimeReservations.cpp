/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/prioritized/SpaceTimeReservations.h"

#include <algorithm>
#include <queue>
#include <tuple>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            int direction(const Cell &a, const Cell &b)
            {
                return b.x > a.x ? 0 : b.x < a.x ? 1 : b.y > a.y ? 2 : 3;
            }
        }  // namespace

        SpaceTimeReservations::SpaceTimeReservations(const OccupancyGrid &grid)
          : grid_(grid), cells_(grid.cellCount())
        {
        }

        void SpaceTimeReservations::reserve(const std::vector<Cell> &path)
        {
            if (path.empty())
                return;
            const int last = static_cast<int>(path.size()) - 1;
            for (int t = 0; t < last; ++t)
            {
                const int c = grid_.index(path[static_cast<std::size_t>(t)]);
                vertex_.insert(key(c, t));
                int &lp = lastPassing_.emplace(c, -1).first->second;
                lp = std::max(lp, t);
                if (path[static_cast<std::size_t>(t)] != path[static_cast<std::size_t>(t) + 1])
                    edge_.insert(key(c, t) * 4 + direction(path[static_cast<std::size_t>(t)], path[static_cast<std::size_t>(t) + 1]));
            }
            parkedFrom_[grid_.index(path.back())] = last;
            lastStep_ = std::max(lastStep_, last);
        }

        bool SpaceTimeReservations::cellFree(const Cell &c, int t) const
        {
            const int idx = grid_.index(c);
            auto parked = parkedFrom_.find(idx);
            if (parked != parkedFrom_.end() && t >= parked->second)
                return false;
            return !vertex_.count(key(idx, t));
        }

        bool SpaceTimeReservations::moveFree(const Cell &a, const Cell &b, int t) const
        {
            if (a == b)
                return true;
            return !edge_.count(key(grid_.index(b), t) * 4 + direction(b, a));
        }

        int SpaceTimeReservations::lastPassing(const Cell &c) const
        {
            auto it = lastPassing_.find(grid_.index(c));
            return it == lastPassing_.end() ? -1 : it->second;
        }

        SpaceTimeSearchResult spaceTimeSearch(const OccupancyGrid &grid, const SpaceTimeReservations &reservations,
                                              const Cell &start, const Cell &goal, const std::vector<int> &distanceToGoal,
                                              const std::function<bool()> &stop)
        {
            SpaceTimeSearchResult result;
            auto h = [&](const Cell &c) { return distanceToGoal[static_cast<std::size_t>(grid.index(c))]; };
            if (h(start) < 0 || !reservations.cellFree(start, 0))
                return result;
            const int horizon = reservations.lastStep() + grid.freeCount() + 1;
            const int finishAfter = reservations.lastPassing(goal);
            struct Node
            {
                Cell cell;
                int t;
                int moves;
                int parent;
            };
            std::vector<Node> nodes{{start, 0, 0, -1}};
            // (f, -t, moves, id): smallest f, then latest step, then fewest moves, then oldest node.
            using Key = std::tuple<int, int, int, int>;
            std::priority_queue<Key, std::vector<Key>, std::greater<Key>> open;
            // The goal cannot count before finishAfter + 1, so f is at least that (still admissible); the tie-break
            // towards later steps then runs along that plateau instead of flooding it.
            auto f = [&](const Cell &c, int t) { return std::max(t + h(c), finishAfter + 1); };
            open.push({f(start, 0), 0, 0, 0});
            std::unordered_set<long long> closed;
            const long long cells = grid.cellCount();
            int found = -1;
            Cell nbrs[5];
            while (!open.empty())
            {
                const int id = std::get<3>(open.top());
                open.pop();
                const Node cur = nodes[static_cast<std::size_t>(id)];
                if (!closed.insert(static_cast<long long>(cur.t) * cells + grid.index(cur.cell)).second)
                    continue;
                if ((++result.expanded & 255u) == 0 && stop && stop())
                {
                    result.stopped = true;
                    return result;
                }
                if (cur.cell == goal && cur.t > finishAfter)
                {
                    found = id;
                    break;
                }
                if (cur.t >= horizon)
                    continue;
                const int n = grid.freeNeighbours(cur.cell, nbrs);
                nbrs[n] = cur.cell;  // waiting
                for (int k = 0; k <= n; ++k)
                {
                    const Cell next = nbrs[k];
                    const int t = cur.t + 1;
                    if (h(next) < 0 || !reservations.cellFree(next, t) || !reservations.moveFree(cur.cell, next, cur.t))
                        continue;
                    if (closed.count(static_cast<long long>(t) * cells + grid.index(next)))
                        continue;
                    const int moves = cur.moves + (next != cur.cell);
                    nodes.push_back({next, t, moves, id});
                    open.push({f(next, t), -t, moves, static_cast<int>(nodes.size()) - 1});
                }
            }
            if (found < 0)
                return result;
            std::vector<Cell> path;
            for (int id = found; id >= 0; id = nodes[static_cast<std::size_t>(id)].parent)
                path.push_back(nodes[static_cast<std::size_t>(id)].cell);
            std::reverse(path.begin(), path.end());
            result.path = std::move(path);
            return result;
        }
    }  // namespace planners
}  // namespace fleet
