#include "allocation/execution/ActionDependencyGraph.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

namespace fleet::execution
{
    void ActionDependencyGraph::build(std::vector<std::vector<Cell>> routes, const std::vector<std::vector<int>> &steps,
                                      const std::vector<int> &startedMoves, const std::vector<int> &completedMoves)
    {
        routes_ = std::move(routes);
        const std::size_t n = routes_.size();
        if (steps.size() != n || (!startedMoves.empty() && startedMoves.size() != n) ||
            (!completedMoves.empty() && completedMoves.size() != n))
            throw std::logic_error("ActionDependencyGraph: one steps list and started count per robot");
        deps_.assign(n, {});
        started_.assign(n, 0);
        completed_.assign(n, 0);
        // Per cell, every visit: (planned arrival step, robot, route index).
        std::map<Cell, std::vector<std::tuple<int, int, std::size_t>>> visits;
        for (std::size_t r = 0; r < n; ++r)
        {
            if (routes_[r].empty() || steps[r].size() != routes_[r].size())
                throw std::logic_error("ActionDependencyGraph: every route needs a first cell and one step per cell");
            deps_[r].assign(routes_[r].size() - 1, {});
            if (!startedMoves.empty())
                started_[r] = std::min<std::size_t>(static_cast<std::size_t>(std::max(0, startedMoves[r])),
                                                    routes_[r].size() - 1);
            if (!completedMoves.empty())
            {
                if (completedMoves[r] < 0 || static_cast<std::size_t>(completedMoves[r]) > started_[r])
                    throw std::logic_error("ActionDependencyGraph: more moves completed than started");
                completed_[r] = static_cast<std::size_t>(completedMoves[r]);
            }
            for (std::size_t k = 0; k < routes_[r].size(); ++k)
                visits[routes_[r][k]].emplace_back(steps[r][k], static_cast<int>(r), k);
        }
        for (auto &[cell, list] : visits)
        {
            (void)cell;
            std::sort(list.begin(), list.end());
            for (std::size_t v = 1; v < list.size(); ++v)
            {
                const auto [stepA, a, ka] = list[v - 1];
                const auto [stepB, b, kb] = list[v];
                (void)stepA;
                (void)stepB;
                const auto bu = static_cast<std::size_t>(b);
                // Robot b's move into the cell waits for robot a's move out of it (index ka: a's route ends there
                // when ka is a's last cell, the never-completing move). A robot that starts in the cell, or whose
                // move into it is already under way, has no such move to hold.
                if (a != b && kb > 0 && kb - 1 >= started_[bu])
                    deps_[bu][kb - 1].emplace_back(a, ka);
            }
        }
    }

    bool ActionDependencyGraph::ready(int robot, std::size_t move) const
    {
        const auto r = static_cast<std::size_t>(robot);
        if (move != started_[r] || move >= moveCount(robot) || completed_[r] != started_[r])
            return false;
        for (const auto &[q, mq] : deps_[r][move])
            if (completed_[static_cast<std::size_t>(q)] <= mq)
                return false;
        return true;
    }

    bool ActionDependencyGraph::tryStart(int robot, std::size_t move)
    {
        const auto r = static_cast<std::size_t>(robot);
        if (move < started_[r])
            return true;
        if (!ready(robot, move))
            return false;
        ++started_[r];
        return true;
    }

    void ActionDependencyGraph::complete(int robot, std::size_t move)
    {
        const auto r = static_cast<std::size_t>(robot);
        if (move >= started_[r])
            throw std::logic_error("ActionDependencyGraph: a move completed before it started");
        completed_[r] = std::max(completed_[r], move + 1);
    }

    bool ActionDependencyGraph::acyclic() const
    {
        // Kahn's algorithm: count incoming edges of every move that has not started, release them in any order.
        const std::size_t n = routes_.size();
        std::vector<std::vector<std::size_t>> incoming(n);
        std::map<MoveId, std::vector<MoveId>> out;
        std::vector<MoveId> queue;
        std::size_t nodes = 0;
        for (std::size_t r = 0; r < n; ++r)
        {
            incoming[r].assign(deps_[r].size(), 0);
            for (std::size_t m = 0; m < deps_[r].size(); ++m)
            {
                ++nodes;
                const MoveId self{static_cast<int>(r), m};
                if (m > 0)
                {
                    ++incoming[r][m];
                    out[{static_cast<int>(r), m - 1}].push_back(self);
                }
                for (const MoveId &d : deps_[r][m])
                    if (d.second < moveCount(d.first))  // a hold until the next plan is no cycle
                    {
                        ++incoming[r][m];
                        out[d].push_back(self);
                    }
                if (incoming[r][m] == 0)
                    queue.push_back(self);
            }
        }
        std::size_t released = 0;
        while (!queue.empty())
        {
            const MoveId m = queue.back();
            queue.pop_back();
            ++released;
            const auto it = out.find(m);
            if (it == out.end())
                continue;
            for (const MoveId &next : it->second)
                if (--incoming[static_cast<std::size_t>(next.first)][next.second] == 0)
                    queue.push_back(next);
        }
        return released == nodes;
    }
}  // namespace fleet::execution
