/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lacam/Guide.h"

#include <algorithm>

namespace fleet
{
    namespace planners
    {
        Guides::Guides(const MapfInstance &instance, int rounds, SplitMix64 &rng, const std::function<bool()> &stop)
            : instance_(instance)
            , paths_(instance.agentCount())
            , cost_(static_cast<std::size_t>(instance.graph->cellCount()), 0)
            , parent_(static_cast<std::size_t>(instance.graph->cellCount()), -1)
            , stamp_(static_cast<std::size_t>(instance.graph->cellCount()), 0)
        {
            for (int round = 0; round < rounds && !stopped_; ++round)
                for (std::size_t a = 0; a < instance.agentCount(); ++a)
                {
                    if ((a & 63) == 0 && stop && stop())
                    {
                        stopped_ = true;
                        break;
                    }
                    if (instance.distance(a, instance.starts[a]) < 0)
                        continue;
                    count(paths_[a], -1);
                    plan(a, rng);
                    count(paths_[a], +1);
                }
            for (std::size_t a = 0; a < paths_.size(); ++a)
                for (std::size_t t = 0; t + 1 < paths_[a].size(); ++t)
                    next_[key(static_cast<int>(a), paths_[a][t])] = paths_[a][t + 1];
        }

        void Guides::count(const CellPath &p, int delta)
        {
            for (std::size_t t = 0; t < p.size(); ++t)
            {
                const std::uint64_t k = key(static_cast<int>(t), p[t]);
                const int n = (use_[k] += delta);
                if (n == 0)
                    use_.erase(k);
            }
        }

        void Guides::plan(std::size_t agent, SplitMix64 &rng)
        {
            // Every cell of a shortest path from the start lies at one step: distance(start) - distance(cell).
            // Dynamic programming layer by layer over those cells: the fewest guide paths met so far.
            const std::vector<int> &dist = instance_.distanceToGoal[agent];
            const GridGraph &graph = *instance_.graph;
            if (++generation_ == 0)
            {
                std::fill(stamp_.begin(), stamp_.end(), 0);
                generation_ = 1;
            }
            const auto uses = [this](int t, int cell)
            {
                const auto it = use_.find(key(t, cell));
                return it == use_.end() ? 0 : it->second;
            };
            const int start = instance_.starts[agent];
            const int length = dist[static_cast<std::size_t>(start)];
            std::vector<int> layer = {start}, nextLayer;
            stamp_[static_cast<std::size_t>(start)] = generation_;
            cost_[static_cast<std::size_t>(start)] = uses(0, start);
            parent_[static_cast<std::size_t>(start)] = -1;
            for (int t = 1; t <= length; ++t)
            {
                nextLayer.clear();
                for (int u : layer)
                {
                    const long base = cost_[static_cast<std::size_t>(u)];
                    for (int k = 0; k < graph.degree(u); ++k)
                    {
                        const int v = graph.neighbours(u)[k];
                        const auto uv = static_cast<std::size_t>(v);
                        if (dist[uv] != length - t)
                            continue;
                        const long c = base + uses(t, v);
                        if (stamp_[uv] != generation_)
                        {
                            stamp_[uv] = generation_;
                            cost_[uv] = c;
                            parent_[uv] = u;
                            nextLayer.push_back(v);
                        }
                        else if (c < cost_[uv] || (c == cost_[uv] && (rng() & 1) != 0))
                        {
                            cost_[uv] = c;
                            parent_[uv] = u;
                        }
                    }
                }
                layer.swap(nextLayer);
            }
            CellPath &p = paths_[agent];
            p.assign(static_cast<std::size_t>(length) + 1, -1);
            int c = instance_.goals[agent];
            for (int t = length; t >= 0; --t)
            {
                p[static_cast<std::size_t>(t)] = c;
                c = parent_[static_cast<std::size_t>(c)];
            }
        }

        long Guides::collisions() const
        {
            long n = 0;
            for (const auto &entry : use_)
                n += static_cast<long>(entry.second) * (entry.second - 1) / 2;
            return n;
        }
    }  // namespace planners
}  // namespace fleet
