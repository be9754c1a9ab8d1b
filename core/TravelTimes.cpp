#include "core/TravelTimes.h"

#include <stdexcept>

namespace fleet
{
    DistanceField::DistanceField(const OccupancyGrid &grid, const Cell &source)
        : source_(source), width_(grid.width()), height_(grid.height())
    {
        dist_.assign(static_cast<std::size_t>(grid.cellCount()), kUnreachable);
        if (grid.blocked(source))
            return;
        // On cell indices: a field is computed for every task cell an allocation meets, some 900 at the first
        // event of 1000 robots.
        std::vector<int> queue;
        queue.reserve(static_cast<std::size_t>(grid.cellCount()));
        const int start = grid.index(source);
        dist_[static_cast<std::size_t>(start)] = 0;
        queue.push_back(start);
        int nbrs[4];
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            const int cur = queue[head];
            const int d = dist_[static_cast<std::size_t>(cur)] + 1;
            const int n = grid.freeNeighbourIndices(cur, nbrs);
            for (int k = 0; k < n; ++k)
                if (dist_[static_cast<std::size_t>(nbrs[k])] == kUnreachable)
                {
                    dist_[static_cast<std::size_t>(nbrs[k])] = d;
                    queue.push_back(nbrs[k]);
                }
        }
    }

    TravelTimes::TravelTimes(const OccupancyGrid &planningGrid, double nominalSpeed)
        : grid_(planningGrid), speed_(nominalSpeed)
    {
        if (!(nominalSpeed > 0.0))
            throw std::invalid_argument("TravelTimes: nominal speed must be positive");
    }

    const DistanceField &TravelTimes::from(const Cell &source) const
    {
        const int key = grid_.inBounds(source) ? grid_.index(source) : -1;
        auto it = cache_.find(key);
        if (it == cache_.end())
            it = cache_.emplace(key, std::make_unique<DistanceField>(grid_, source)).first;
        return *it->second;
    }

    int TravelTimes::steps(const Cell &a, const Cell &b) const
    {
        return from(a).steps(b);
    }

    std::optional<double> TravelTimes::seconds(const Cell &a, const Cell &b) const
    {
        const int s = steps(a, b);
        if (s == DistanceField::kUnreachable)
            return std::nullopt;
        return s / speed_;
    }
}  // namespace fleet
