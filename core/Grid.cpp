#include "core/Grid.h"

#include <algorithm>
#include <stdexcept>

namespace fleet
{
    OccupancyGrid::OccupancyGrid(int width, int height) : width_(width), height_(height)
    {
        if (width <= 0 || height <= 0)
            throw std::invalid_argument("OccupancyGrid: dimensions must be positive");
        cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    }

    void OccupancyGrid::setBlocked(int x, int y, bool value)
    {
        if (!inBounds(x, y))
            throw std::out_of_range("OccupancyGrid::setBlocked: cell outside the grid");
        cells_[static_cast<std::size_t>(index(x, y))] = value ? 1 : 0;
    }

    int OccupancyGrid::freeCount() const
    {
        return static_cast<int>(std::count(cells_.begin(), cells_.end(), std::uint8_t{0}));
    }
}  // namespace fleet
