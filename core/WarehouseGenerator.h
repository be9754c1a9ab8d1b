#ifndef FLEET_CORE_WAREHOUSEGENERATOR_
#define FLEET_CORE_WAREHOUSEGENERATOR_

#include <cstdint>

#include "core/Grid.h"

namespace fleet
{
    /** \brief An axis-aligned block of cells [x, x + width) x [y, y + height). */
    struct CellRect
    {
        int x{0};
        int y{0};
        int width{0};
        int height{0};
        bool contains(const Cell &c) const
        {
            return c.x >= x && c.y >= y && c.x < x + width && c.y < y + height;
        }
    };

    /** \brief Parameters of the warehouse layout of the paper's Fig. 1, all in cells. Rows of shelf blocks run
        along x, separated by aisles; a row is cut into blocks by cross-aisles; the bottom of the map is an open
        spawn zone; the outside is a wall. Block lengths are drawn per block from [shelfLengthMin, shelfLengthMax]. */
    struct WarehouseParams
    {
        int width{36};
        int height{22};
        int wall{1};
        int aisleWidth{2};
        int crossAisleWidth{2};
        int shelfDepth{2};
        int shelfLengthMin{4};
        int shelfLengthMax{8};
        int spawnDepth{3};
        std::uint64_t seed{1};
    };

    struct Warehouse
    {
        OccupancyGrid grid;
        CellRect spawnZone;
    };

    /** \brief Builds the layout; throws InputError (field names under "map.generator") when the parameters
        leave no room for it. Same parameters and seed, same grid. */
    Warehouse generateWarehouse(const WarehouseParams &params);
}  // namespace fleet

#endif
