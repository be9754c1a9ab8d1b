#include "allocation/policies/ExecutionGate.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace fleet
{
    void ExecutionGate::setPlans(std::vector<std::vector<Cell>> routes, const std::vector<std::vector<int>> &steps,
                                 const ZoneOf &zoneOf, std::vector<int> zoneCapacity)
    {
        routes_ = std::move(routes);
        capacity_ = std::move(zoneCapacity);
        visits_.assign(routes_.size(), {});
        visitOfEntry_.assign(routes_.size(), {});
        order_.assign(capacity_.size(), {});
        granted_.assign(routes_.size(), -1);
        std::vector<std::tuple<int, int, int, int>> entries;  // step, robot, visit, zone
        for (std::size_t r = 0; r < routes_.size(); ++r)
        {
            if (routes_[r].empty() || steps[r].size() != routes_[r].size())
                throw std::logic_error("ExecutionGate: every route needs a start cell and one step per cell");
            for (std::size_t k = 0; k < routes_[r].size(); ++k)
            {
                const int zone = zoneOf(routes_[r][k]);
                if (zone < 0 || zone >= static_cast<int>(capacity_.size()))
                    throw std::logic_error("ExecutionGate: a route cell lies in no zone");
                if (visits_[r].empty() || visits_[r].back().zone != zone)
                    visits_[r].push_back({zone, k, k, steps[r][k]});
                visits_[r].back().last = k;
                visitOfEntry_[r].push_back(static_cast<int>(visits_[r].size()) - 1);
            }
            for (std::size_t v = 0; v < visits_[r].size(); ++v)
                entries.emplace_back(visits_[r][v].step, static_cast<int>(r), static_cast<int>(v), visits_[r][v].zone);
        }
        std::sort(entries.begin(), entries.end());  // by planned step, then robot: the plan's order
        for (const auto &[step, r, v, zone] : entries)
        {
            (void)step;
            visits_[static_cast<std::size_t>(r)][static_cast<std::size_t>(v)].orderPosition =
                order_[static_cast<std::size_t>(zone)].size();
            order_[static_cast<std::size_t>(zone)].push_back({r, v});
        }
    }

    std::size_t ExecutionGate::lastReached(int q, const std::vector<std::size_t> &progress) const
    {
        // Heading to waypoint p means route entry p (waypoint p - 1, or the start) was the last one reached.
        const auto &route = routes_[static_cast<std::size_t>(q)];
        return std::min(progress[static_cast<std::size_t>(q)], route.size() - 1);
    }

    bool ExecutionGate::visitDone(int q, int v, const std::vector<std::size_t> &progress) const
    {
        return visits_[static_cast<std::size_t>(q)][static_cast<std::size_t>(v)].last < lastReached(q, progress);
    }

    std::size_t ExecutionGate::heading(int q, const std::vector<std::size_t> &progress) const
    {
        const auto qu = static_cast<std::size_t>(q);
        const std::size_t last = lastReached(q, progress);
        const bool going = granted_[qu] >= static_cast<long>(progress[qu]);
        return std::min(last + (going ? 1 : 0), routes_[qu].size() - 1);
    }

    bool ExecutionGate::visitEntered(int q, int v, const std::vector<std::size_t> &progress) const
    {
        return visits_[static_cast<std::size_t>(q)][static_cast<std::size_t>(v)].first <= heading(q, progress);
    }

    void ExecutionGate::grant(int robot, std::size_t waypoint)
    {
        auto &g = granted_[static_cast<std::size_t>(robot)];
        g = std::max(g, static_cast<long>(waypoint));
    }

    bool ExecutionGate::admits(int robot, std::size_t waypoint, const std::vector<std::size_t> &progress) const
    {
        const auto r = static_cast<std::size_t>(robot);
        if (r >= routes_.size() || waypoint + 1 >= routes_[r].size())
            return true;  // not a planned move: nothing to keep
        const Cell target = routes_[r][waypoint + 1];
        for (std::size_t q = 0; q < routes_.size(); ++q)
        {
            if (q == r)
                continue;
            const auto qi = static_cast<int>(q);
            if (routes_[q][lastReached(qi, progress)] == target || routes_[q][heading(qi, progress)] == target)
                return false;
        }
        const int v = visitOfEntry_[r][waypoint + 1];
        return v == visitOfEntry_[r][waypoint] || zoneAdmits(robot, v, progress);
    }

    bool ExecutionGate::zoneAdmits(int robot, int v, const std::vector<std::size_t> &progress) const
    {
        const auto r = static_cast<std::size_t>(robot);
        const Visit &visit = visits_[r][static_cast<std::size_t>(v)];
        const auto &order = order_[static_cast<std::size_t>(visit.zone)];
        int inside = 0;
        for (std::size_t p = 0; p < visit.orderPosition; ++p)
        {
            const auto [q, u] = order[p];
            if (!visitEntered(q, u, progress))
                return false;  // someone planned before has not even arrived
            inside += !visitDone(q, u, progress);
        }
        return inside < capacity_[static_cast<std::size_t>(visit.zone)];
    }
}  // namespace fleet
