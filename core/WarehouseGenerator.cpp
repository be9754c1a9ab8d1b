#include "core/WarehouseGenerator.h"

#include <algorithm>

#include "core/Error.h"
#include "core/Random.h"

namespace fleet
{
    namespace
    {
        void fill(OccupancyGrid &g, const CellRect &r)
        {
            for (int y = r.y; y < r.y + r.height; ++y)
                for (int x = r.x; x < r.x + r.width; ++x)
                    g.setBlocked(x, y, true);
        }

        void check(bool ok, const std::string &field, const std::string &what)
        {
            if (!ok)
                throw InputError("map.generator." + field, what);
        }
    }  // namespace

    Warehouse generateWarehouse(const WarehouseParams &p)
    {
        check(p.width >= 8 && p.width <= 2000, "width", "must be in [8, 2000]");
        check(p.height >= 8 && p.height <= 2000, "height", "must be in [8, 2000]");
        check(p.wall >= 0 && 2 * p.wall < std::min(p.width, p.height) - 4, "wall", "too thick for the map");
        check(p.aisleWidth >= 1, "aisle_width", "must be >= 1");
        check(p.crossAisleWidth >= 1, "cross_aisle_width", "must be >= 1");
        check(p.shelfDepth >= 1, "shelf_depth", "must be >= 1");
        check(p.shelfLengthMin >= 1 && p.shelfLengthMax >= p.shelfLengthMin, "shelf_length",
              "must be [min, max] with 1 <= min <= max");
        check(p.spawnDepth >= 1 && p.spawnDepth < p.height - 2 * p.wall - 2, "spawn_depth", "does not fit the map");

        Warehouse w{OccupancyGrid(p.width, p.height), {}};
        fill(w.grid, {0, 0, p.width, p.wall});
        fill(w.grid, {0, p.height - p.wall, p.width, p.wall});
        fill(w.grid, {0, 0, p.wall, p.height});
        fill(w.grid, {p.width - p.wall, 0, p.wall, p.height});
        w.spawnZone = {p.wall, p.height - p.wall - p.spawnDepth, p.width - 2 * p.wall, p.spawnDepth};

        // Shelf rows between the top aisle and the aisle above the spawn zone.
        auto rng = makeRng(p.seed, RandomStream::Map);
        const int xEnd = p.width - p.wall - p.crossAisleWidth;  // last column a block may occupy + 1
        const int yEnd = w.spawnZone.y - p.aisleWidth;
        for (int y = p.wall + p.aisleWidth; y + p.shelfDepth <= yEnd; y += p.shelfDepth + p.aisleWidth)
            for (int x = p.wall + p.crossAisleWidth; x < xEnd;)
            {
                const int len = std::min(uniformInt(rng, p.shelfLengthMin, p.shelfLengthMax), xEnd - x);
                fill(w.grid, {x, y, len, p.shelfDepth});
                x += len + p.crossAisleWidth;
            }
        return w;
    }
}  // namespace fleet
