#include "core/Inflation.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace fleet
{
    OccupancyGrid inflate(const OccupancyGrid &grid, double radius)
    {
        if (!(radius >= 0.0) || !std::isfinite(radius))
            throw std::invalid_argument("inflate: radius must be finite and non-negative");
        const int reach = static_cast<int>(std::floor(radius));
        // For each row offset dy, the widest dx with dx^2 + dy^2 <= r^2: the disc as horizontal spans.
        std::vector<int> span(static_cast<std::size_t>(reach) + 1);
        for (int dy = 0; dy <= reach; ++dy)
            span[static_cast<std::size_t>(dy)] =
                static_cast<int>(std::floor(std::sqrt(std::max(0.0, radius * radius - double(dy) * dy)) + 1e-9));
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
                    for (int xx = std::max(0, x - w); xx <= std::min(grid.width() - 1, x + w); ++xx)
                        out.setBlocked(xx, yy, true);
                }
            }
        return out;
    }
}  // namespace fleet
