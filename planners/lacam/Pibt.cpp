/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lacam/Pibt.h"

#include <algorithm>
#include <array>
#include <utility>

#include "planners/lacam/Guide.h"

namespace fleet
{
    namespace planners
    {
        Pibt::Pibt(const MapfInstance &instance, bool swap, bool dodge)
            : instance_(instance)
            , swap_(swap)
            , dodge_(dodge)
            , occupiedNow_(static_cast<std::size_t>(instance.graph->cellCount()), -1)
            , occupiedNext_(static_cast<std::size_t>(instance.graph->cellCount()), -1)
            , stamp_(static_cast<std::size_t>(instance.graph->cellCount()), 0)
        {
        }

        bool Pibt::next(const std::vector<int> &from, const std::vector<int> &order,
                        const std::vector<CellConstraint> &fixed, SplitMix64 &rng, std::vector<int> &to)
        {
            const std::size_t n = from.size();
            from_ = &from;
            to_ = &to;
            to.assign(n, -1);
            for (std::size_t i = 0; i < n; ++i)
                occupiedNow_[static_cast<std::size_t>(from[i])] = static_cast<int>(i);
            bool ok = true;
            for (const CellConstraint &c : fixed)
            {
                const int other = occupiedNow_[static_cast<std::size_t>(c.cell)];
                if (occupiedNext_[static_cast<std::size_t>(c.cell)] != -1 ||
                    (other != -1 && other != c.agent && to[static_cast<std::size_t>(other)] == from[c.agent]))
                {
                    ok = false;
                    break;
                }
                to[static_cast<std::size_t>(c.agent)] = c.cell;
                occupiedNext_[static_cast<std::size_t>(c.cell)] = c.agent;
            }
            if (ok)
            {
                for (int agent : order)
                    if (to[static_cast<std::size_t>(agent)] == -1)
                        move(agent, -1, rng);
                ok = valid();
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                occupiedNow_[static_cast<std::size_t>(from[i])] = -1;
                if (to[i] != -1)
                    occupiedNext_[static_cast<std::size_t>(to[i])] = -1;
            }
            for (const CellConstraint &c : fixed)
                occupiedNext_[static_cast<std::size_t>(c.cell)] = -1;
            return ok;
        }

        bool Pibt::move(int agent, int pusher, SplitMix64 &rng)
        {
            const std::vector<int> &from = *from_;
            std::vector<int> &to = *to_;
            const std::size_t a = static_cast<std::size_t>(agent);
            const int here = from[a];
            const GridGraph &graph = *instance_.graph;
            const std::vector<int> &dist = instance_.distanceToGoal[a];
            // Candidates: current cell and neighbours, nearest to the goal first, random among equals.
            std::array<std::pair<std::uint64_t, int>, 5> candidates;
            const std::vector<int> *pusherDist =
                pusher != -1 && dodge_ ? &instance_.distanceToGoal[static_cast<std::size_t>(pusher)] : nullptr;
            const int pusherLeft =
                pusherDist ? (*pusherDist)[static_cast<std::size_t>(from[static_cast<std::size_t>(pusher)])] : 0;
            // Order: when dodging, cells off the pusher's way first; then distance to the goal, then the guide
            // path's next cell, then cells no agent holds now, then random.
            const int guided = guides_ != nullptr ? guides_->next(agent, here) : -1;
            const auto key = [&](int c)
            {
                const std::size_t ci = static_cast<std::size_t>(c);
                const std::uint64_t inWay = pusherDist && (*pusherDist)[ci] < pusherLeft ? 1 : 0;
                const std::uint64_t offGuide = c != guided ? 1 : 0;
                const std::uint64_t held = c != here && occupiedNow_[ci] != -1 ? 1 : 0;
                return (inWay << 62) | (static_cast<std::uint64_t>(dist[ci]) << 32) | (offGuide << 31) | (held << 30) |
                       (rng() >> 34);
            };
            int count = 0;
            candidates[static_cast<std::size_t>(count++)] = {key(here), here};
            for (int k = 0; k < graph.degree(here); ++k)
            {
                const int c = graph.neighbours(here)[k];
                candidates[static_cast<std::size_t>(count++)] = {key(c), c};
            }
            std::sort(candidates.begin(), candidates.begin() + count);
            const int partner = swap_ ? swapPartner(agent, candidates[0].second) : -1;
            if (partner != -1)
                std::reverse(candidates.begin(), candidates.begin() + count);
            for (int k = 0; k < count; ++k)
            {
                const int cell = candidates[static_cast<std::size_t>(k)].second;
                if (occupiedNext_[static_cast<std::size_t>(cell)] != -1)
                    continue;
                const int other = occupiedNow_[static_cast<std::size_t>(cell)];
                if (other != -1 && other != agent && to[static_cast<std::size_t>(other)] == here)
                    continue;  // would swap with an agent that already moves onto this cell
                to[a] = cell;
                occupiedNext_[static_cast<std::size_t>(cell)] = agent;
                if (other != -1 && other != agent && to[static_cast<std::size_t>(other)] == -1 &&
                    !move(other, agent, rng))
                    continue;  // the occupant could not make room; it stays and holds the cell
                if (partner != -1 && cell != here && to[static_cast<std::size_t>(partner)] == -1 &&
                    occupiedNext_[static_cast<std::size_t>(here)] == -1)
                {
                    to[static_cast<std::size_t>(partner)] = here;  // pulled into the cell this agent leaves
                    occupiedNext_[static_cast<std::size_t>(here)] = partner;
                }
                return true;
            }
            to[a] = here;
            occupiedNext_[static_cast<std::size_t>(here)] = agent;
            return false;
        }

        int Pibt::swapPartner(int agent, int cell) const
        {
            const int other = occupiedNow_[static_cast<std::size_t>(cell)];
            if (other == -1 || other == agent || (*to_)[static_cast<std::size_t>(other)] != -1)
                return -1;
            const int here = (*from_)[static_cast<std::size_t>(agent)];
            if (swapRequired(agent, other, here, cell) && swapPossible(cell, here))
                return other;
            return -1;
        }

        bool Pibt::swapRequired(int pusher, int puller, int pusherCell, int pullerCell) const
        {
            const GridGraph &graph = *instance_.graph;
            const std::vector<int> &toPusherGoal = instance_.distanceToGoal[static_cast<std::size_t>(pusher)];
            const std::vector<int> &toPullerGoal = instance_.distanceToGoal[static_cast<std::size_t>(puller)];
            const auto d = [](const std::vector<int> &table, int c) { return table[static_cast<std::size_t>(c)]; };
            int back = pusherCell, front = pullerCell;
            for (int steps = 0; steps < graph.cellCount() && d(toPusherGoal, front) < d(toPusherGoal, back); ++steps)
            {
                int ahead = -1, room = 0;
                for (int k = 0; k < graph.degree(front); ++k)
                {
                    const int c = graph.neighbours(front)[k];
                    if (c == back)
                        continue;
                    ++room;
                    ahead = c;
                }
                if (room >= 2)
                    return false;  // the puller can step aside here
                if (room == 0)
                    break;  // a dead end
                back = front;
                front = ahead;
            }
            return d(toPullerGoal, back) < d(toPullerGoal, front);
        }

        bool Pibt::swapPossible(int pusherCell, int pullerCell) const
        {
            const GridGraph &graph = *instance_.graph;
            int front = pusherCell, back = pullerCell;
            for (int steps = 0; steps < graph.cellCount() && back != pusherCell; ++steps)
            {
                int behind = -1, room = 0;
                for (int k = 0; k < graph.degree(back); ++k)
                {
                    const int c = graph.neighbours(back)[k];
                    if (c == front)
                        continue;
                    ++room;
                    behind = c;
                }
                if (room >= 2)
                    return true;
                if (room == 0)
                    return false;
                front = back;
                back = behind;
            }
            return false;
        }

        bool Pibt::valid() const
        {
            const std::vector<int> &from = *from_;
            const std::vector<int> &to = *to_;
            if (++round_ == 0)
            {
                std::fill(stamp_.begin(), stamp_.end(), 0);
                round_ = 1;
            }
            for (std::size_t i = 0; i < to.size(); ++i)
            {
                std::uint32_t &mark = stamp_[static_cast<std::size_t>(to[i])];
                if (mark == round_)
                    return false;  // vertex conflict
                mark = round_;
                const int other = occupiedNow_[static_cast<std::size_t>(to[i])];
                if (other != -1 && other != static_cast<int>(i) && to[static_cast<std::size_t>(other)] == from[i])
                    return false;  // swap conflict
            }
            return true;
        }
    }  // namespace planners
}  // namespace fleet
