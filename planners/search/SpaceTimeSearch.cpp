/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/SpaceTimeSearch.h"

#include <algorithm>
#include <cstdint>
#include <queue>
#include <unordered_map>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            struct Node
            {
                int cell;
                int t;  // = g: every action, waits included, costs 1
                int f;
                int conflicts;
                int parent;
                bool terminal;  // "finish here": the goal reached for good
                bool dead;      // expanded or superseded by a better node of the same state
            };

            struct StateInfo
            {
                int node;  // current best node of this state
                bool closed;
            };

            /** The parts the A* and the focal search share: node pool, merged states, successors. */
            class SearchCore
            {
            public:
                SearchCore(const GridGraph &graph, const SpaceTimeQuery &q) : graph_(graph), q_(q)
                {
                    const int constraintEnd = q.constraints ? q.constraints->maxTime() : -1;
                    const int avoidEnd = q.avoid ? q.avoid->horizon() : 0;
                    cap_ = std::max({constraintEnd, avoidEnd, earliestFinish()}) + 1;
                    nodes_.reserve(1024);
                    states_.reserve(2048);
                }

                int earliestFinish() const
                {
                    return q_.constraints ? q_.constraints->earliestFinish(q_.goal) : 0;
                }
                int h(int cell) const
                {
                    return (*q_.distances)[static_cast<std::size_t>(cell)];
                }
                std::uint64_t key(int cell, int t) const
                {
                    return (static_cast<std::uint64_t>(std::min(t, cap_)) << 32) | static_cast<std::uint32_t>(cell);
                }

                /** Adds a node for (cell, t) unless the state is closed or already has a node at least as good;
                    returns its index or -1. */
                int offer(int cell, int t, int conflicts, int parent)
                {
                    const std::uint64_t k = key(cell, t);
                    auto it = states_.find(k);
                    if (it != states_.end())
                    {
                        if (it->second.closed)
                            return -1;
                        Node &old = nodes_[static_cast<std::size_t>(it->second.node)];
                        if (old.t < t || (old.t == t && old.conflicts <= conflicts))
                            return -1;
                        old.dead = true;
                    }
                    const int idx = static_cast<int>(nodes_.size());
                    nodes_.push_back({cell, t, t + h(cell), conflicts, parent, false, false});
                    states_[k] = {idx, false};
                    return idx;
                }

                /** Marks the node's state closed; false when the node is stale. */
                bool close(int idx)
                {
                    Node &n = nodes_[static_cast<std::size_t>(idx)];
                    if (n.dead)
                        return false;
                    n.dead = true;
                    if (!n.terminal)
                        states_[key(n.cell, n.t)].closed = true;
                    return true;
                }

                /** A terminal copy of a goal node that may finish here, or -1. */
                int terminalFor(int idx)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    if (n.cell != q_.goal || n.t < earliestFinish())
                        return -1;
                    const int extra = q_.avoid ? q_.avoid->visitsAfter(q_.goal, n.t) : 0;
                    nodes_.push_back({n.cell, n.t, n.t, n.conflicts + extra, idx, true, false});
                    return static_cast<int>(nodes_.size()) - 1;
                }

                /** Calls emit(index) for every new successor node of \e idx. */
                template <typename Emit>
                void expand(int idx, Emit emit)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    const int nt = n.t + 1;
                    const int deg = graph_.degree(n.cell);
                    const int *nb = graph_.neighbours(n.cell);
                    for (int k = -1; k < deg; ++k)
                    {
                        const int v = k < 0 ? n.cell : nb[k];
                        if (h(v) < 0)
                            continue;
                        if (q_.constraints &&
                            (q_.constraints->vertexForbidden(v, nt) || q_.constraints->edgeForbidden(n.cell, v, n.t)))
                            continue;
                        const int c = n.conflicts + (q_.avoid ? q_.avoid->moveConflicts(n.cell, v, n.t) : 0);
                        const int child = offer(v, nt, c, idx);
                        if (child >= 0)
                            emit(child);
                    }
                }

                SpaceTimeResult finish(int terminal, int lowerBound, long expanded)
                {
                    SpaceTimeResult r;
                    r.found = true;
                    r.expanded = expanded;
                    r.conflicts = nodes_[static_cast<std::size_t>(terminal)].conflicts;
                    for (int i = nodes_[static_cast<std::size_t>(terminal)].parent; i >= 0;
                         i = nodes_[static_cast<std::size_t>(i)].parent)
                        r.path.push_back(nodes_[static_cast<std::size_t>(i)].cell);
                    std::reverse(r.path.begin(), r.path.end());
                    r.lowerBound = std::min(lowerBound, static_cast<int>(r.path.size()) - 1);
                    return r;
                }

                const Node &node(int idx) const
                {
                    return nodes_[static_cast<std::size_t>(idx)];
                }

            private:
                const GridGraph &graph_;
                const SpaceTimeQuery &q_;
                int cap_;
                std::vector<Node> nodes_;
                std::unordered_map<std::uint64_t, StateInfo> states_;
            };

            bool unsolvableAtOnce(const SpaceTimeQuery &q)
            {
                return (*q.distances)[static_cast<std::size_t>(q.start)] < 0 ||
                       (q.constraints && q.constraints->vertexForbidden(q.start, 0));
            }

            struct AStarEntry
            {
                int f, conflicts, t;
                std::uint32_t seq;
                int idx;
                bool operator>(const AStarEntry &o) const
                {
                    if (f != o.f)
                        return f > o.f;
                    if (conflicts != o.conflicts)
                        return conflicts > o.conflicts;
                    if (t != o.t)
                        return t < o.t;
                    return seq > o.seq;
                }
            };
        }  // namespace

        SpaceTimeResult spaceTimeAStar(const GridGraph &graph, const SpaceTimeQuery &query,
                                       const std::function<bool()> &stop)
        {
            SpaceTimeResult fail;
            if (unsolvableAtOnce(query))
                return fail;
            SearchCore core(graph, query);
            std::priority_queue<AStarEntry, std::vector<AStarEntry>, std::greater<AStarEntry>> open;
            std::uint32_t seq = 0;
            auto push = [&](int idx) {
                const Node &n = core.node(idx);
                open.push({n.f, n.conflicts, n.t, seq++, idx});
            };
            push(core.offer(query.start, 0, 0, -1));
            long expanded = 0;
            while (!open.empty())
            {
                const AStarEntry e = open.top();
                open.pop();
                if (!core.close(e.idx))
                    continue;
                if (core.node(e.idx).terminal)
                    return core.finish(e.idx, e.f, expanded);
                if ((++expanded & 1023) == 0 && stop && stop())
                {
                    fail.stopped = true;
                    fail.expanded = expanded;
                    return fail;
                }
                const int terminal = core.terminalFor(e.idx);
                if (terminal >= 0)
                    push(terminal);
                core.expand(e.idx, push);
            }
            fail.expanded = expanded;
            return fail;
        }

        namespace
        {
            struct ByF
            {
                int f;
                std::uint32_t seq;
                int idx;
                bool operator>(const ByF &o) const
                {
                    return f != o.f ? f > o.f : seq > o.seq;
                }
            };
            struct ByFocal
            {
                int conflicts, f, t;
                std::uint32_t seq;
                int idx;
                bool operator>(const ByFocal &o) const
                {
                    if (conflicts != o.conflicts)
                        return conflicts > o.conflicts;
                    if (f != o.f)
                        return f > o.f;
                    if (t != o.t)
                        return t < o.t;
                    return seq > o.seq;
                }
            };
            template <typename T>
            using MinHeap = std::priority_queue<T, std::vector<T>, std::greater<T>>;
        }  // namespace

        SpaceTimeResult spaceTimeFocal(const GridGraph &graph, const SpaceTimeQuery &query, double w,
                                       const std::function<bool()> &stop)
        {
            SpaceTimeResult fail;
            if (unsolvableAtOnce(query))
                return fail;
            SearchCore core(graph, query);
            MinHeap<ByF> open;     // every live node, for f_min
            MinHeap<ByF> waiting;  // live nodes with f above the focal bound
            MinHeap<ByFocal> focal;
            std::uint32_t seq = 0;
            double bound = 0.0;
            auto push = [&](int idx) {
                const Node &n = core.node(idx);
                const std::uint32_t s = seq++;
                open.push({n.f, s, idx});
                if (n.f <= bound)
                    focal.push({n.conflicts, n.f, n.t, s, idx});
                else
                    waiting.push({n.f, s, idx});
            };
            push(core.offer(query.start, 0, 0, -1));
            long expanded = 0;
            int fmin = -1;
            while (true)
            {
                while (!open.empty() && core.node(open.top().idx).dead)
                    open.pop();
                if (open.empty())
                    break;
                if (open.top().f > fmin)
                {
                    fmin = open.top().f;
                    bound = w * fmin + 1e-9;
                    while (!waiting.empty() && waiting.top().f <= bound)
                    {
                        const ByF e = waiting.top();
                        waiting.pop();
                        const Node &n = core.node(e.idx);
                        if (!n.dead)
                            focal.push({n.conflicts, n.f, n.t, e.seq, e.idx});
                    }
                }
                while (!focal.empty() && core.node(focal.top().idx).dead)
                    focal.pop();
                if (focal.empty())
                    break;  // cannot happen: the open minimum is always in focal
                const int idx = focal.top().idx;
                focal.pop();
                core.close(idx);
                if (core.node(idx).terminal)
                    return core.finish(idx, fmin, expanded);
                if ((++expanded & 1023) == 0 && stop && stop())
                {
                    fail.stopped = true;
                    fail.expanded = expanded;
                    return fail;
                }
                const int terminal = core.terminalFor(idx);
                if (terminal >= 0)
                    push(terminal);
                core.expand(idx, push);
            }
            fail.expanded = expanded;
            return fail;
        }
    }  // namespace planners
}  // namespace fleet
