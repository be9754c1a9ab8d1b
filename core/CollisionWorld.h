#ifndef FLEET_CORE_COLLISIONWORLD_
#define FLEET_CORE_COLLISIONWORLD_

#include <memory>
#include <vector>

#include "core/Grid.h"
#include "core/Pose.h"
#include "core/Scenario.h"
#include "core/WarehouseGenerator.h"

namespace fleet
{
    /** \brief Covers the occupied cells of \e grid with few disjoint rectangles: maximal runs along each row,
        then runs of equal extent in consecutive rows stacked into one rectangle. */
    std::vector<CellRect> mergeOccupiedCells(const OccupancyGrid &grid);

    /** \brief Footprint collision queries against the obstacles of an occupancy grid, answered by FCL: the
        robot's disc (or box) against obstacle boxes in a dynamic AABB-tree broad phase. The map border counts
        as an obstacle. FCL types stay inside the implementation. */
    class CollisionWorld
    {
    public:
        enum class Geometry
        {
            MergedRectangles,  ///< mergeOccupiedCells(): few boxes (the default)
            BoxPerCell         ///< one box per occupied cell (for comparison in benchmarks)
        };

        CollisionWorld(const OccupancyGrid &grid, const RobotLimits &limits,
                       Geometry geometry = Geometry::MergedRectangles);
        ~CollisionWorld();
        CollisionWorld(const CollisionWorld &) = delete;
        CollisionWorld &operator=(const CollisionWorld &) = delete;

        /** \brief True when the footprint at \e pose overlaps an obstacle or leaves the map. */
        bool collides(const Pose &pose) const;
        /** \brief Number of obstacle boxes in the broad phase (border included). */
        std::size_t obstacleCount() const;
        /** \brief Queries answered so far. */
        long queryCount() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace fleet

#endif
