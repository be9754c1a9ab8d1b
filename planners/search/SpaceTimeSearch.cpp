/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/SpaceTimeSearch.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            using Node = SpaceTimeWorkspace::NodeRecord;

            struct StateInfo
            {
                int node;  // current best node of this state
                bool closed;
            };

            constexpr int kNoLatest = std::numeric_limits<int>::max() / 2;

            /** Slots of the visited-state table at the start of every search (64 KB: stays in the cache). */
            constexpr std::size_t kInitialSlots = 4096;

            /** The parts the A* and the focal search share: node pool, merged states, successors. */
            class SearchCore
            {
            public:
                SearchCore(const GridGraph &graph, const SpaceTimeQuery &q)
                    : graph_(graph), q_(q), ws_(q.workspace ? *q.workspace : ownWorkspace_), nodes_(ws_.nodes)
                {
                    nodes_.clear();
                    earliestFinish_ = q.constraints ? q.constraints->earliestFinish(q.goal) : 0;
                    fFloor_ = q.boundByEarliestFinish ? earliestFinish_ : 0;
                    const int constraintEnd = q.constraints ? q.constraints->maxTime() : -1;
                    const int avoidEnd = q.avoid ? q.avoid->horizon() : 0;
                    cap_ = std::max({constraintEnd, avoidEnd, earliestFinish()}) + 1;
                    nodes_.reserve(1024);
                    ws_.used = 0;
                    if (ws_.slots.size() != kInitialSlots || ++ws_.generation == 0)
                    {
                        // A table grown by a large search is dropped: random probes into it would miss the cache.
                        ws_.slots.assign(kInitialSlots, SpaceTimeWorkspace::StateSlot{0, 0, 0});
                        ws_.generation = 1;
                    }
                }

                int earliestFinish() const
                {
                    return earliestFinish_;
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
                    const int moves = q_.preferFewerMoves && parent >= 0
                                          ? nodes_[static_cast<std::size_t>(parent)].moves +
                                                (nodes_[static_cast<std::size_t>(parent)].cell != cell ? 1 : 0)
                                          : 0;
                    StateInfo *info = lookup(cell, t);
                    if (info != nullptr)
                    {
                        if (info->closed)
                            return -1;
                        Node &old = nodes_[static_cast<std::size_t>(info->node)];
                        if (old.t < t || (old.t == t && (old.conflicts < conflicts ||
                                                         (old.conflicts == conflicts && old.moves <= moves))))
                            return -1;
                        kill(old);
                    }
                    const int idx = static_cast<int>(nodes_.size());
                    nodes_.push_back({cell, t, std::max(t + h(cell), fFloor_), conflicts, moves, parent, false, false});
                    countLive(nodes_.back().f, +1);
                    store(cell, t, {idx, false});
                    return idx;
                }

                /** Smallest f of a live node, searching upward from \e from; -1 when none is left. */
                int lowestLiveF(int from) const
                {
                    for (int f = std::max(from, 0); f < static_cast<int>(live_.size()); ++f)
                        if (live_[static_cast<std::size_t>(f)] > 0)
                            return f;
                    return -1;
                }

                void countLive(int f, int delta)
                {
                    if (static_cast<int>(live_.size()) <= f)
                        live_.resize(static_cast<std::size_t>(f) + 1, 0);
                    live_[static_cast<std::size_t>(f)] += delta;
                }

                void kill(Node &n)
                {
                    n.dead = true;
                    countLive(n.f, -1);
                }

                /** The slot of \e key: its own, or the empty one where it would go. */
                SpaceTimeWorkspace::StateSlot &slotOf(std::uint64_t key)
                {
                    const std::size_t mask = ws_.slots.size() - 1;
                    std::uint64_t x = key * 0x9E3779B97F4A7C15ULL;
                    std::size_t i = static_cast<std::size_t>(x ^ (x >> 32)) & mask;
                    while (true)
                    {
                        SpaceTimeWorkspace::StateSlot &slot = ws_.slots[i];
                        if (slot.stamp != ws_.generation || slot.key == key)
                            return slot;
                        i = (i + 1) & mask;
                    }
                }

                StateInfo *lookup(int cell, int t)
                {
                    const SpaceTimeWorkspace::StateSlot &slot = slotOf(key(cell, t));
                    if (slot.stamp != ws_.generation)
                        return nullptr;
                    scratch_ = {slot.node >= 0 ? slot.node : -slot.node - 2, slot.node < 0};
                    return &scratch_;
                }

                void store(int cell, int t, const StateInfo &info)
                {
                    const std::uint64_t k = key(cell, t);
                    SpaceTimeWorkspace::StateSlot *slot = &slotOf(k);
                    if (slot->stamp != ws_.generation)
                    {
                        if (2 * (ws_.used + 1) > ws_.slots.size())
                        {
                            grow();
                            slot = &slotOf(k);
                        }
                        ++ws_.used;
                        slot->key = k;
                        slot->stamp = ws_.generation;
                    }
                    slot->node = info.closed ? -info.node - 2 : info.node;
                }

                /** Doubles the table, keeping the current generation's states. */
                void grow()
                {
                    std::vector<SpaceTimeWorkspace::StateSlot> old(2 * ws_.slots.size(),
                                                                   SpaceTimeWorkspace::StateSlot{0, 0, 0});
                    old.swap(ws_.slots);
                    const std::uint32_t current = ws_.generation;
                    ws_.generation = 1;
                    for (const auto &slot : old)
                        if (slot.stamp == current)
                        {
                            SpaceTimeWorkspace::StateSlot &moved = slotOf(slot.key);
                            moved = slot;
                            moved.stamp = 1;
                        }
                }

                /** Marks the node's state closed; false when the node is stale. */
                bool close(int idx)
                {
                    Node &n = nodes_[static_cast<std::size_t>(idx)];
                    if (n.dead)
                        return false;
                    kill(n);
                    if (!n.terminal)
                        store(n.cell, n.t, {idx, true});
                    return true;
                }

                /** A terminal copy of a goal node that may finish here, or -1. */
                int terminalFor(int idx)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    if (n.cell != q_.goal || n.t < earliestFinish() ||
                        (q_.constraints && n.t > q_.constraints->latestFinish()))
                        return -1;
                    const int extra =
                        q_.avoid && q_.countGoalVisitsAfterArrival ? q_.avoid->visitsAfter(q_.goal, n.t) : 0;
                    nodes_.push_back({n.cell, n.t, n.t, n.conflicts + extra, n.moves, idx, true, false});
                    countLive(n.t, +1);
                    return static_cast<int>(nodes_.size()) - 1;
                }

                /** Calls emit(index) for every new successor node of \e idx. */
                template <typename Emit>
                void expand(int idx, Emit emit)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    const int nt = n.t + 1;
                    const int latest = q_.constraints ? q_.constraints->latestFinish() : kNoLatest;
                    if (nt > latest)
                        return;  // past the latest finish: no successor can still finish in time
                    const int deg = graph_.degree(n.cell);
                    const int *nb = graph_.neighbours(n.cell);
                    for (int k = -1; k < deg; ++k)
                    {
                        const int v = k < 0 ? n.cell : nb[k];
                        if (h(v) < 0 || nt + h(v) > latest)
                            continue;  // unreachable, or the goal no longer reachable by the latest finish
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
                int earliestFinish_{0};
                int fFloor_{0};  // lower bound on every f: the earliest finish when the query asks for it
                SpaceTimeWorkspace ownWorkspace_;
                SpaceTimeWorkspace &ws_;
                std::vector<Node> &nodes_;
                std::vector<int> live_;  // live (open) nodes per f value
                StateInfo scratch_{0, false};
            };

            bool unsolvableAtOnce(const SpaceTimeQuery &q)
            {
                return (*q.distances)[static_cast<std::size_t>(q.start)] < 0 ||
                       (q.constraints &&
                        (q.constraints->vertexForbidden(q.start, 0) || !q.constraints->canFinishAt(q.goal)));
            }

            struct AStarEntry
            {
                int f, conflicts, t, moves;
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
                    if (moves != o.moves)
                        return moves > o.moves;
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
            if (stop && stop())
            {
                fail.stopped = true;  // before the set-up, which may have to grow the workspace
                return fail;
            }
            SearchCore core(graph, query);
            std::priority_queue<AStarEntry, std::vector<AStarEntry>, std::greater<AStarEntry>> open;
            std::uint32_t seq = 0;
            auto push = [&](int idx)
            {
                const Node &n = core.node(idx);
                open.push({n.f, n.conflicts, n.t, n.moves, seq++, idx});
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
            if (stop && stop())
            {
                fail.stopped = true;  // before the set-up, which may have to grow the workspace
                return fail;
            }
            SearchCore core(graph, query);
            // f values are small integers and f_min never decreases (consistent heuristic): live nodes are counted
            // per f, and nodes above the focal bound wait in per-f buckets, so only the focal list is a heap.
            std::vector<std::vector<int>> waiting;
            MinHeap<ByFocal> focal;
            std::uint32_t seq = 0;
            int fmin = 0;
            int released = -1;  // buckets up to here have been moved into focal
            auto push = [&](int idx)
            {
                const Node &n = core.node(idx);
                if (n.f <= released)
                {
                    focal.push({n.conflicts, n.f, n.t, seq++, idx});
                    return;
                }
                if (static_cast<int>(waiting.size()) <= n.f)
                    waiting.resize(static_cast<std::size_t>(n.f) + 1);
                waiting[static_cast<std::size_t>(n.f)].push_back(idx);
            };
            push(core.offer(query.start, 0, 0, -1));
            long expanded = 0;
            while (true)
            {
                fmin = core.lowestLiveF(fmin);
                if (fmin < 0)
                    break;
                const int bound = static_cast<int>(w * fmin + 1e-9);
                for (; released < bound && released + 1 < static_cast<int>(waiting.size()); ++released)
                    for (int idx : waiting[static_cast<std::size_t>(released) + 1])
                    {
                        const Node &n = core.node(idx);
                        if (!n.dead)
                            focal.push({n.conflicts, n.f, n.t, seq++, idx});
                    }
                released = std::max(released, bound);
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
