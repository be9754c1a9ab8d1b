#include "core/Inflation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace fleet
{
    OccupancyGrid inflate(const OccupancyGrid &grid, double radius)
    {
        if (!(radius >= 0.0) || !std::isfinite(radius))
            throw std::invalid_argument("inflate: radius must be finite and non-negative");
        // A cell at offset (dx, dy) from an obstacle cell is blocked when the disc of this radius at its centre
        // reaches the obstacle's unit square: hypot(max(0, |dx| - 1/2), max(0, |dy| - 1/2)) <= r. For each row
        // offset dy, the widest such dx: the dilation as horizontal spans.
        const int reach = static_cast<int>(std::floor(radius + 0.5 + 1e-9));
        std::vector<int> span(static_cast<std::size_t>(reach) + 1);
        for (int dy = 0; dy <= reach; ++dy)
        {
            const double ey = std::max(0.0, dy - 0.5);
            const double room = radius * radius - ey * ey;
            span[static_cast<std::size_t>(dy)] =
                room < -1e-9 ? -1 : static_cast<int>(std::floor(std::sqrt(std::max(0.0, room)) + 0.5 + 1e-9));
        }
        OccupancyGrid out(grid.width(), grid.height());
        for (int y = 0; y < grid.height(); ++y)
            for (int x = 0; x < grid.width(); ++x)
            {
                if (!grid.blocked(x, y))
                    continue;
                for (int dy = -reach; dy <= reach; ++dy)
                {
                    const int yy = y + dy;
                    if (yy < 0 || yy >= grid.height())
                        continue;
                    const int w = span[static_cast<std::size_t>(std::abs(dy))];
                    if (w < 0)
                        continue;
                    for (int xx = std::max(0, x - w); xx <= std::min(grid.width() - 1, x + w); ++xx)
                        out.setBlocked(xx, yy, true);
                }
            }
        return out;
    }
}  // namespace fleet
