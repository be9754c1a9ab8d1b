#include "tests/planners/support/PlanValidator.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <map>
#include <queue>
#include <set>

namespace fleet
{
    namespace test
    {
        namespace
        {
            bool freeCell(const OccupancyGrid &g, Cell c)
            {
                return c.x >= 0 && c.y >= 0 && c.x < g.width() && c.y < g.height() && !g.blocked(c.x, c.y);
            }
            std::string str(Cell c)
            {
                return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")";
            }
        }  // namespace

        Verdict validatePlan(const OccupancyGrid &grid, const std::vector<Cell> &starts, const std::vector<Cell> &goals,
                             const std::vector<std::vector<Cell>> &input, long window)
        {
            Verdict v;
            if (input.size() != starts.size())
            {
                v.error = "wrong number of paths";
                return v;
            }
            std::vector<std::vector<Cell>> paths = input;
            for (std::size_t i = 0; i < paths.size(); ++i)
            {
                auto &p = paths[i];
                if (p.empty())
                {
                    v.error = "empty path " + std::to_string(i);
                    return v;
                }
                while (p.size() > 1 && p[p.size() - 1] == p[p.size() - 2])
                    p.pop_back();
                if (!(p.front() == starts[i]) || !(p.back() == goals[i]))
                {
                    v.error = "agent " + std::to_string(i) + " wrong start or goal";
                    return v;
                }
                for (std::size_t t = 0; t < p.size(); ++t)
                {
                    if (!freeCell(grid, p[t]))
                    {
                        v.error = "agent " + std::to_string(i) + " on a blocked cell " + str(p[t]);
                        return v;
                    }
                    if (t > 0 && std::abs(p[t].x - p[t - 1].x) + std::abs(p[t].y - p[t - 1].y) > 1)
                    {
                        v.error = "agent " + std::to_string(i) + " jumps at t=" + std::to_string(t);
                        return v;
                    }
                }
                v.soc += static_cast<long>(p.size()) - 1;
                v.makespan = std::max(v.makespan, static_cast<long>(p.size()) - 1);
            }
            auto pos = [&](std::size_t i, long t)
            {
                const auto &p = paths[i];
                return p[static_cast<std::size_t>(std::min<long>(t, static_cast<long>(p.size()) - 1))];
            };
            const long lastChecked = window < 0 ? v.makespan : std::min(window, v.makespan);
            for (long t = 0; t <= lastChecked; ++t)
                for (std::size_t i = 0; i < paths.size(); ++i)
                    for (std::size_t j = i + 1; j < paths.size(); ++j)
                    {
                        if (pos(i, t) == pos(j, t))
                        {
                            v.error = "vertex conflict " + std::to_string(i) + "/" + std::to_string(j) + " at " +
                                      str(pos(i, t)) + " t=" + std::to_string(t);
                            return v;
                        }
                        if (t < lastChecked && pos(i, t) == pos(j, t + 1) && pos(j, t) == pos(i, t + 1))
                        {
                            v.error = "swap " + std::to_string(i) + "/" + std::to_string(j) + " t=" + std::to_string(t);
                            return v;
                        }
                    }
            v.valid = true;
            return v;
        }

        int bfsDistance(const OccupancyGrid &grid, Cell from, Cell to)
        {
            if (!freeCell(grid, from) || !freeCell(grid, to))
                return -1;
            std::map<Cell, int> dist{{from, 0}};
            std::deque<Cell> q{from};
            while (!q.empty())
            {
                const Cell c = q.front();
                q.pop_front();
                if (c == to)
                    return dist[c];
                const Cell next[4] = {{c.x, c.y - 1}, {c.x, c.y + 1}, {c.x - 1, c.y}, {c.x + 1, c.y}};
                for (const Cell &n : next)
                    if (freeCell(grid, n) && dist.emplace(n, dist[c] + 1).second)
                        q.push_back(n);
            }
            return -1;
        }

        std::optional<long> bruteForceSoc(const OccupancyGrid &grid, const std::vector<Cell> &starts,
                                          const std::vector<Cell> &goals, int maxUnpaidWait, long maxCost)
        {
            const std::size_t k = starts.size();
            using State = std::vector<int>;  // k positions (y * w + x), then k unpaid waits
            const int w = grid.width();
            auto cellOf = [w](int i) { return Cell{i % w, i / w}; };
            State start(2 * k, 0);
            for (std::size_t i = 0; i < k; ++i)
                start[i] = starts[i].y * w + starts[i].x;
            std::vector<int> goal(k);
            for (std::size_t i = 0; i < k; ++i)
                goal[i] = goals[i].y * w + goals[i].x;
            using Entry = std::pair<long, State>;
            std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
            std::map<State, long> best{{start, 0}};
            open.push({0, start});
            while (!open.empty())
            {
                const Entry e = open.top();
                open.pop();
                if (best[e.second] < e.first)
                    continue;
                bool done = true;
                for (std::size_t i = 0; i < k; ++i)
                    done = done && e.second[i] == goal[i];
                if (done)
                    return e.first;
                // Enumerate every joint action: each agent waits or moves to one of four neighbours.
                std::vector<int> choice(k, 0);
                while (true)
                {
                    State next = e.second;
                    long cost = e.first;
                    bool ok = true;
                    for (std::size_t i = 0; i < k && ok; ++i)
                    {
                        const Cell c = cellOf(e.second[i]);
                        const Cell moves[5] = {c, {c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
                        const Cell n = moves[choice[i]];
                        if (!freeCell(grid, n))
                        {
                            ok = false;
                            break;
                        }
                        next[i] = n.y * w + n.x;
                        const bool atGoal = e.second[i] == goal[i];
                        if (atGoal && choice[i] == 0)  // free for now; paid if it leaves later (saturates)
                            next[k + i] = std::min(e.second[k + i] + 1, maxUnpaidWait + 1);
                        else if (atGoal)
                        {
                            if (e.second[k + i] > maxUnpaidWait)
                                ok = false;  // waited too long to leave again (the oracle's only restriction)
                            cost += e.second[k + i] + 1;
                            next[k + i] = 0;
                        }
                        else
                        {
                            cost += 1;
                            next[k + i] = 0;
                        }
                    }
                    for (std::size_t i = 0; i < k && ok; ++i)
                        for (std::size_t j = i + 1; j < k && ok; ++j)
                            if (next[i] == next[j] || (next[i] == e.second[j] && next[j] == e.second[i]))
                                ok = false;
                    if (ok && cost <= maxCost)
                    {
                        auto it = best.find(next);
                        if (it == best.end() || it->second > cost)
                        {
                            best[next] = cost;
                            open.push({cost, next});
                        }
                    }
                    std::size_t d = 0;
                    while (d < k && ++choice[d] == 5)
                        choice[d++] = 0;
                    if (d == k)
                        break;
                }
            }
            return std::nullopt;
        }
    }  // namespace test
}  // namespace fleet
