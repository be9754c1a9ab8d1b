/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/Sipps.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <queue>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            constexpr int kForever = SafeInterval::kForever;

            /** One interval of a cell's time line: a safe interval or a run of claimed steps (soft). */
            struct Segment
            {
                int lo;
                int hi;
                bool soft;
            };

            /** The time line of a cell with safe intervals \e f: the claimed run before the first one (when
                the cell is claimed at t = 0), then each safe interval followed by the claimed run after it. */
            class Timeline
            {
            public:
                explicit Timeline(const IntervalSpan &f) : f_(f), lead_(f.empty() || f.front().lo > 0 ? 1 : 0)
                {
                }
                int count() const
                {
                    if (f_.empty())
                        return 1;
                    return lead_ + 2 * static_cast<int>(f_.size()) - (f_.back().hi == kForever ? 1 : 0);
                }
                Segment at(int k) const
                {
                    if (lead_ == 1 && k == 0)
                        return {0, f_.empty() ? kForever : f_.front().lo - 1, true};
                    const int j = k - lead_;
                    const auto i = static_cast<std::size_t>(j / 2);
                    if (j % 2 == 0)
                        return {f_[i].lo, f_[i].hi, false};
                    return {f_[i].hi + 1, i + 1 < f_.size() ? f_[i + 1].lo - 1 : kForever, true};
                }
                /** The segment holding step \e t. */
                int containing(int t) const
                {
                    const auto it = std::lower_bound(f_.begin(), f_.end(), t,
                                                     [](const SafeInterval &i, int s) { return i.hi < s; });
                    if (it == f_.end())
                        return count() - 1;
                    const int k = lead_ + 2 * static_cast<int>(it - f_.begin());
                    return it->lo <= t ? k : k - 1;
                }

            private:
                IntervalSpan f_;
                int lead_;
            };

            struct Node
            {
                int cell;
                int segment;
                int t;  // arrival
                int c;  // collisions so far
                int parent;
                int nextLabel;  // next arrival kept for the same state, -1
                bool dead;      // expanded, or dominated before it was
            };
            struct Entry
            {
                int c;
                int f;
                int negT;
                int terminal;  // 0: finishing here, 1: a state to expand (finishing first on ties)
                std::uint32_t seq;
                int idx;
                bool operator>(const Entry &o) const
                {
                    if (c != o.c)
                        return c > o.c;
                    if (f != o.f)
                        return f > o.f;
                    if (terminal != o.terminal)
                        return terminal > o.terminal;
                    if (negT != o.negT)
                        return negT > o.negT;
                    return seq > o.seq;
                }
            };

            class Search
            {
            public:
                Search(const GridGraph &graph, const SippsQuery &q)
                    : graph_(graph), q_(q), ws_(q.workspace != nullptr ? *q.workspace : local_)
                {
                    ws_.begin(static_cast<std::size_t>(graph.cellCount()));
                }

                SpaceTimeResult run(const std::function<bool()> &stop)
                {
                    SpaceTimeResult out;
                    if (h(q_.start) < 0)
                        return out;
                    const Timeline start(intervalsOf(q_.start));
                    const int k0 = start.containing(0);
                    offer(q_.start, k0, 0, start.at(k0).soft ? 1 : 0, -1);
                    while (!open_.empty())
                    {
                        const Entry e = open_.top();
                        open_.pop();
                        if (e.terminal == 0)
                        {
                            out.found = true;
                            out.conflicts = e.c;
                            out.lowerBound = -e.negT;
                            out.expanded = expanded_;
                            out.path = path(e.idx);
                            return out;
                        }
                        Node &n = nodes_[static_cast<std::size_t>(e.idx)];
                        if (n.dead)
                            continue;
                        n.dead = true;
                        if ((++expanded_ & 127) == 0 && stop && stop())
                        {
                            out.stopped = true;
                            out.expanded = expanded_;
                            return out;
                        }
                        expand(e.idx);
                    }
                    out.expanded = expanded_;
                    return out;
                }

            private:
                const IntervalSpan &intervalsOf(int cell)
                {
                    return ws_.recordOf(*q_.obstacles, cell, true).intervals;
                }
                int h(int cell) const
                {
                    return (*q_.distances)[static_cast<std::size_t>(cell)];
                }

                /** Keeps arrival (t, c) at (cell, segment) unless an arrival kept there has no more collisions and
                    is no later; drops the open ones it dominates. */
                void offer(int cell, int segment, int t, int c, int parent)
                {
                    offer(cell, ws_.recordOf(*q_.obstacles, cell, true).firstState, segment, t, c, parent);
                }
                /** The same, with the first state slot of \e cell's record known. */
                void offer(int cell, int firstState, int segment, int t, int c, int parent)
                {
                    const int f = t + h(cell);
                    if (f > q_.costLimit)
                        return;
                    const auto slot = static_cast<std::size_t>(firstState + segment);
                    for (int i = ws_.best[slot]; i >= 0; i = nodes_[static_cast<std::size_t>(i)].nextLabel)
                    {
                        Node &o = nodes_[static_cast<std::size_t>(i)];
                        if (o.c <= c && o.t <= t)
                            return;
                        if (c <= o.c && t <= o.t)
                            o.dead = true;  // harmless once expanded: the new one dominates what it produced
                    }
                    const int idx = static_cast<int>(nodes_.size());
                    nodes_.push_back({cell, segment, t, c, parent, ws_.best[slot], false});
                    ws_.best[slot] = idx;
                    open_.push({c, f, -t, 1, seq_++, idx});
                }

                void expand(int idx)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    const Timeline line(intervalsOf(n.cell));
                    const Segment here = line.at(n.segment);
                    if (n.cell == q_.goal)
                        finish(idx, line);
                    if (here.hi != kForever)  // wait into the next interval
                        offer(n.cell, n.segment + 1, here.hi + 1, n.c + (line.at(n.segment + 1).soft ? 1 : 0), idx);
                    const int *nb = graph_.neighbours(n.cell);
                    for (int k = 0; k < graph_.degree(n.cell); ++k)
                    {
                        const int v = nb[k];
                        if (h(v) < 0)
                            continue;
                        const SippWorkspace::CellRecord &record = ws_.recordOf(*q_.obstacles, v, true);
                        const Timeline there(record.intervals);
                        const int count = there.count();
                        for (int s = there.containing(n.t + 1); s < count; ++s)
                        {
                            const Segment seg = there.at(s);
                            if (here.hi != kForever && seg.lo > here.hi + 1)
                                break;
                            const int a = std::max(n.t + 1, seg.lo);
                            if (a + h(v) > q_.costLimit)
                                break;  // later intervals are reached later still
                            const int c = n.c + (seg.soft ? 1 : 0);
                            // A swap at departure d needs a path on n.cell at d + 1 and on v at d: none inside a
                            // safe interval of either (v at d = a - 1 is in this interval when a > seg.lo, else in
                            // the one before it, of the other kind).
                            const bool hereClaimed = here.soft || a - 1 == here.hi;
                            const bool thereClaimed = a > seg.lo ? seg.soft : !seg.soft;
                            if (!hereClaimed || !thereClaimed || !q_.obstacles->moveForbidden(n.cell, v, a - 1))
                            {
                                offer(v, record.firstState, s, a, c, idx);
                                continue;
                            }
                            offer(v, record.firstState, s, a, c + 1, idx);  // through the swap
                            // or the first departure after it that swaps with nothing, in the same two intervals
                            for (int d = a; d <= here.hi && d + 1 <= seg.hi; ++d)
                                if (!q_.obstacles->moveForbidden(n.cell, v, d))
                                {
                                    offer(v, record.firstState, s, d + 1, c, idx);
                                    break;
                                }
                        }
                    }
                }

                /** Offers to finish at node \e idx on the goal: staying there from its arrival on meets every
                    claimed run after its interval; not when the goal is claimed for ever. */
                void finish(int idx, const Timeline &line)
                {
                    const Node &n = nodes_[static_cast<std::size_t>(idx)];
                    const Segment last = line.at(line.count() - 1);
                    if (last.soft)
                        return;
                    int c = n.c;
                    for (int s = n.segment + 1; s < line.count(); ++s)
                        c += line.at(s).soft ? 1 : 0;
                    if (bestFinish_ && (bestFinish_->c < c || (bestFinish_->c == c && bestFinish_->f <= n.t)))
                        return;
                    bestFinish_ = Entry{c, n.t, -n.t, 0, seq_++, idx};
                    open_.push(*bestFinish_);
                }

                CellPath path(int idx) const
                {
                    return pathOfChain(nodes_, idx);
                }

                const GridGraph &graph_;
                const SippsQuery &q_;
                SippWorkspace local_;
                SippWorkspace &ws_;
                std::vector<Node> nodes_;
                std::optional<Entry> bestFinish_;  // the best finish offered so far
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
                std::uint32_t seq_{0};
                long expanded_{0};
            };
        }  // namespace

        SpaceTimeResult sipps(const GridGraph &graph, const SippsQuery &query, const std::function<bool()> &stop)
        {
            Search search(graph, query);
            return search.run(stop);
        }
    }  // namespace planners
}  // namespace fleet
