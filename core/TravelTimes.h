#ifndef FLEET_CORE_TRAVELTIMES_
#define FLEET_CORE_TRAVELTIMES_

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    /** \brief 4-connected BFS distances (in moves) from one source cell to every cell of a grid. */
    class DistanceField
    {
    public:
        static constexpr int kUnreachable = -1;

        DistanceField(const OccupancyGrid &grid, const Cell &source);

        const Cell &source() const
        {
            return source_;
        }
        /** \brief Moves from the source to \e c, or kUnreachable (also for blocked or out-of-grid cells). */
        int steps(const Cell &c) const
        {
            return inBounds(c) ? dist_[static_cast<std::size_t>(c.y * width_ + c.x)] : kUnreachable;
        }
        bool reachable(const Cell &c) const
        {
            return steps(c) != kUnreachable;
        }
        /** \brief Moves from the source to every cell, row-major (index y * width + x), kUnreachable where none. */
        const std::vector<int> &values() const
        {
            return dist_;
        }

    private:
        bool inBounds(const Cell &c) const
        {
            return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
        }
        Cell source_;
        int width_;
        int height_;
        std::vector<int> dist_;
    };

    /** \brief Travel times tau(p_a, p_b) of eq. (17): 4-connected shortest-path moves on the planning grid
        divided by the nominal speed (cells per second). One BFS distance field per source, computed on first
        use and cached. Not thread-safe. */
    class TravelTimes
    {
    public:
        TravelTimes(const OccupancyGrid &planningGrid, double nominalSpeed);

        /** \brief Seconds from \e a to \e b, or nullopt when \e b cannot be reached from \e a. */
        std::optional<double> seconds(const Cell &a, const Cell &b) const;
        /** \brief Moves from \e a to \e b, or DistanceField::kUnreachable. */
        int steps(const Cell &a, const Cell &b) const;
        /** \brief The (cached) distance field from \e source. */
        const DistanceField &from(const Cell &source) const;

        double nominalSpeed() const
        {
            return speed_;
        }
        const OccupancyGrid &grid() const
        {
            return grid_;
        }
        std::size_t cachedSources() const
        {
            return cache_.size();
        }

    private:
        OccupancyGrid grid_;  // a copy: TravelTimes stays valid when the caller's grid moves
        double speed_;
        mutable std::unordered_map<int, std::unique_ptr<DistanceField>> cache_;
    };
}  // namespace fleet

#endif
