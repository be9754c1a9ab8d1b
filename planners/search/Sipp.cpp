/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/Sipp.h"

#include <algorithm>
#include <cstdint>
#include <queue>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            struct Node
            {
                int cell;
                int interval;  // index into the cell's safe intervals
                int t;         // earliest arrival found
                int parent;
                bool dead;
            };
            struct Entry
            {
                int f;
                int h;
                std::uint32_t seq;
                int idx;
                bool operator>(const Entry &o) const
                {
                    if (f != o.f)
                        return f > o.f;
                    if (h != o.h)
                        return h > o.h;
                    return seq > o.seq;
                }
            };

            class Search
            {
            public:
                Search(const GridGraph &graph, const SippQuery &q)
                    : graph_(graph), q_(q), ws_(q.workspace != nullptr ? *q.workspace : local_)
                {
                    ws_.begin(static_cast<std::size_t>(graph.cellCount()));
                }

                const SippWorkspace::CellRecord &recordOf(int cell)
                {
                    return ws_.recordOf(*q_.reservations, cell);
                }
                const IntervalSpan &intervalsOf(int cell)
                {
                    return recordOf(cell).intervals;
                }
                int h(int cell) const
                {
                    return (*q_.distances)[static_cast<std::size_t>(cell)];
                }
                SpaceTimeResult run(const std::function<bool()> &stop)
                {
                    SpaceTimeResult out;
                    if (h(q_.start) < 0)
                        return out;
                    const auto &goalIntervals = intervalsOf(q_.goal);
                    if (goalIntervals.empty() || goalIntervals.back().hi != SafeInterval::kForever)
                        return out;  // the goal is held for ever by a reserved path
                    floor_ = goalIntervals.back().lo;
                    const auto &startIntervals = intervalsOf(q_.start);
                    if (startIntervals.empty() || startIntervals.front().lo != 0)
                        return out;  // the start is taken at t = 0
                    offer(q_.start, 0, 0, -1);
                    while (!open_.empty())
                    {
                        const Entry e = open_.top();
                        open_.pop();
                        Node &n = nodes_[static_cast<std::size_t>(e.idx)];
                        if (n.dead)
                            continue;
                        n.dead = true;  // expanded
                        const SafeInterval here = intervalsOf(n.cell)[static_cast<std::size_t>(n.interval)];
                        if (n.cell == q_.goal && here.hi == SafeInterval::kForever)
                        {
                            out.found = true;
                            out.lowerBound = n.t;
                            out.expanded = expanded_;
                            out.path = path(e.idx);
                            return out;
                        }
                        if ((++expanded_ & 127) == 0 && stop && stop())
                        {
                            out.stopped = true;
                            out.expanded = expanded_;
                            return out;
                        }
                        expand(e.idx, here);
                    }
                    out.expanded = expanded_;
                    return out;
                }

            private:
                void offer(int cell, int interval, int t, int parent)
                {
                    // A state is kept at its earliest arrival; an earlier arrival found after the state was expanded
                    // reopens it (the f plateau below a late-free goal is searched nearest-the-goal first, so this
                    // happens there; the cost stays optimal, as f stays a lower bound). Nearest first halved the
                    // states expanded by LNS's repairs on a 1,000-agent warehouse against earliest arrivals first.
                    const auto slot = static_cast<std::size_t>(recordOf(cell).firstState + interval);
                    const int known = ws_.best[slot];
                    if (known >= 0)
                    {
                        Node &old = nodes_[static_cast<std::size_t>(known)];
                        if (old.t <= t)
                            return;
                        old.dead = true;
                    }
                    const int f = std::max(t + h(cell), floor_);
                    if (f > q_.costLimit)
                        return;
                    const int idx = static_cast<int>(nodes_.size());
                    nodes_.push_back({cell, interval, t, parent, false});
                    ws_.best[slot] = idx;
                    open_.push({f, h(cell), seq_++, idx});
                }

                void expand(int idx, const SafeInterval here)
                {
                    const Node n = nodes_[static_cast<std::size_t>(idx)];
                    const int *nb = graph_.neighbours(n.cell);
                    for (int k = 0; k < graph_.degree(n.cell); ++k)
                    {
                        const int v = nb[k];
                        if (h(v) < 0)
                            continue;
                        const IntervalSpan iv = intervalsOf(v);
                        // The first interval still open at t + 1 (intervals are sorted and disjoint).
                        const auto first = std::lower_bound(iv.begin(), iv.end(), n.t + 1,
                                                            [](const SafeInterval &i, int t) { return i.hi < t; });
                        for (auto j = static_cast<std::size_t>(first - iv.begin()); j < iv.size(); ++j)
                        {
                            const SafeInterval there = iv[j];
                            // Depart at d in [t, here.hi], arrive d + 1 in [there.lo, there.hi].
                            if (here.hi != SafeInterval::kForever && there.lo > here.hi + 1)
                                break;
                            if (there.hi != SafeInterval::kForever && there.hi < n.t + 1)
                                continue;
                            int d = std::max(n.t, there.lo - 1);
                            if (std::max(d + 1 + h(v), floor_) > q_.costLimit)
                                break;  // later intervals are reached later still
                            const long latest = std::min<long>(here.hi, there.hi == SafeInterval::kForever
                                                                            ? SafeInterval::kForever
                                                                            : static_cast<long>(there.hi) - 1);
                            // A reserved move v -> n.cell between d and d + 1 puts a path on n.cell at d + 1, so only
                            // the departure at the interval's last step can swap with one.
                            if (d == here.hi && d <= latest && q_.reservations->moveForbidden(n.cell, v, d))
                                ++d;
                            if (d > latest)
                                continue;
                            offer(v, static_cast<int>(j), d + 1, idx);
                        }
                    }
                }

                CellPath path(int idx) const
                {
                    return pathOfChain(nodes_, idx);
                }

                const GridGraph &graph_;
                const SippQuery &q_;
                SippWorkspace local_;
                SippWorkspace &ws_;
                std::vector<Node> nodes_;
                std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
                std::uint32_t seq_{0};
                long expanded_{0};
                int floor_{0};
            };
        }  // namespace

        void SippWorkspace::begin(std::size_t cellCount)
        {
            if (cells.size() != cellCount)
            {
                cells.assign(cellCount, CellRecord{});
                generation = 0;
            }
            if (++generation == 0)  // wrapped: no stamp may look current
            {
                for (CellRecord &r : cells)
                    r.stamp = 0;
                generation = 1;
            }
            best.clear();
        }

        const SippWorkspace::CellRecord &SippWorkspace::recordOf(const SafeIntervalTable &table, int cell, bool gaps)
        {
            CellRecord &r = cells[static_cast<std::size_t>(cell)];
            if (r.stamp != generation)
            {
                r.stamp = generation;
                const std::vector<SafeInterval> &iv = table.intervals(cell);
                r.intervals = {iv.data(), iv.size()};
                r.firstState = static_cast<int>(best.size());
                best.resize(best.size() + (gaps ? 2 * iv.size() + 1 : iv.size()), -1);
            }
            return r;
        }

        SpaceTimeResult sipp(const GridGraph &graph, const SippQuery &query, const std::function<bool()> &stop)
        {
            Search search(graph, query);
            return search.run(stop);
        }
    }  // namespace planners
}  // namespace fleet
