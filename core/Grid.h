#ifndef FLEET_CORE_GRID_
#define FLEET_CORE_GRID_

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fleet
{
    /** \brief A grid cell: x is the column, y the row counted from the top (the MovingAI convention). */
    struct Cell
    {
        int x{0};
        int y{0};
        bool operator==(const Cell &o) const
        {
            return x == o.x && y == o.y;
        }
        bool operator!=(const Cell &o) const
        {
            return !(*this == o);
        }
        bool operator<(const Cell &o) const
        {
            return y != o.y ? y < o.y : x < o.x;
        }
    };

    /** \brief A point of the continuous workspace, in cell units. */
    struct Vec2
    {
        double x{0.0};
        double y{0.0};
    };

    /** \brief Continuous position of a cell's centre, eq. (3): p = (x + 0.5, y + 0.5). */
    inline Vec2 cellCentre(const Cell &c)
    {
        return {c.x + 0.5, c.y + 0.5};
    }

    /** \brief The cell that contains a continuous point (floor of each coordinate). */
    inline Cell cellOf(const Vec2 &p)
    {
        return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
    }

    /** \brief Binary occupancy grid G of eq. (1): 1 = obstacle, 0 = free. Row-major, index = y * width + x.
        Cells outside the grid count as blocked. The same type holds the planning grid G~. */
    class OccupancyGrid
    {
    public:
        OccupancyGrid() = default;
        /** \brief A width x height grid, all free. */
        OccupancyGrid(int width, int height);

        int width() const
        {
            return width_;
        }
        int height() const
        {
            return height_;
        }
        int cellCount() const
        {
            return width_ * height_;
        }
        bool inBounds(int x, int y) const
        {
            return x >= 0 && y >= 0 && x < width_ && y < height_;
        }
        bool inBounds(const Cell &c) const
        {
            return inBounds(c.x, c.y);
        }
        int index(int x, int y) const
        {
            return y * width_ + x;
        }
        int index(const Cell &c) const
        {
            return index(c.x, c.y);
        }
        Cell cellAt(int index) const
        {
            return {index % width_, index / width_};
        }
        /** \brief True for an obstacle cell, and for any cell outside the grid. */
        bool blocked(int x, int y) const
        {
            return !inBounds(x, y) || cells_[static_cast<std::size_t>(index(x, y))] != 0;
        }
        bool blocked(const Cell &c) const
        {
            return blocked(c.x, c.y);
        }
        bool free(int x, int y) const
        {
            return !blocked(x, y);
        }
        bool free(const Cell &c) const
        {
            return !blocked(c);
        }
        void setBlocked(int x, int y, bool value);
        /** \brief Number of free cells. */
        int freeCount() const;
        /** \brief Raw row-major occupancy, 1 = blocked. */
        const std::vector<std::uint8_t> &data() const
        {
            return cells_;
        }

        /** \brief Free 4-connected neighbours of \e c in the fixed order +x, -x, +y, -y, written to \e out;
            returns how many. The fixed order is what makes every search deterministic. */
        int freeNeighbours(const Cell &c, Cell out[4]) const
        {
            static const int dx[4] = {1, -1, 0, 0};
            static const int dy[4] = {0, 0, 1, -1};
            int n = 0;
            for (int k = 0; k < 4; ++k)
                if (free(c.x + dx[k], c.y + dy[k]))
                    out[n++] = {c.x + dx[k], c.y + dy[k]};
            return n;
        }
        /** \brief freeNeighbours() on row-major cell indices (index(c) of a cell inside the grid), in the same
            order, without converting cells: for searches that visit every cell of a map, many times. */
        int freeNeighbourIndices(int index, int out[4]) const
        {
            const int x = index % width_;
            int n = 0;
            const auto add = [&](int j)
            {
                if (!cells_[static_cast<std::size_t>(j)])
                    out[n++] = j;
            };
            if (x + 1 < width_)
                add(index + 1);
            if (x > 0)
                add(index - 1);
            if (index + width_ < width_ * height_)
                add(index + width_);
            if (index >= width_)
                add(index - width_);
            return n;
        }

        bool operator==(const OccupancyGrid &o) const
        {
            return width_ == o.width_ && height_ == o.height_ && cells_ == o.cells_;
        }

    private:
        int width_{0};
        int height_{0};
        std::vector<std::uint8_t> cells_;
    };
}  // namespace fleet

#endif
