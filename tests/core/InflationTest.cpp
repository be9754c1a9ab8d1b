// Inflation against a brute-force oracle: a cell is blocked in G~ iff the disc of radius r at its centre reaches
// some obstacle cell's unit square.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/Inflation.h"

namespace
{
    fleet::OccupancyGrid randomGrid(int w, int h, double density, std::mt19937 &rng)
    {
        fleet::OccupancyGrid g(w, h);
        std::bernoulli_distribution obstacle(density);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (obstacle(rng))
                    g.setBlocked(x, y, true);
        return g;
    }

    bool bruteForceBlocked(const fleet::OccupancyGrid &g, int x, int y, double r)
    {
        for (int oy = 0; oy < g.height(); ++oy)
            for (int ox = 0; ox < g.width(); ++ox)
                if (g.blocked(ox, oy))
                {
                    // Nearest point of the square [ox, ox + 1] x [oy, oy + 1] to the centre (x + 0.5, y + 0.5).
                    const double px = std::clamp(x + 0.5, double(ox), ox + 1.0);
                    const double py = std::clamp(y + 0.5, double(oy), oy + 1.0);
                    if (std::hypot(px - (x + 0.5), py - (y + 0.5)) <= r + 1e-12)
                        return true;
                }
        return false;
    }
}  // namespace

TEST(Inflation, MatchesBruteForceDiscOnRandomGrids)
{
    std::mt19937 rng(7);
    for (double r : {0.0, 0.4, 0.5, 0.71, 1.0, 1.2, 1.5, 2.0, 2.3, 3.0, 4.0, 4.49})
        for (int trial = 0; trial < 5; ++trial)
        {
            const auto g = randomGrid(17, 13, 0.08, rng);
            const auto inflated = fleet::inflate(g, r);
            for (int y = 0; y < g.height(); ++y)
                for (int x = 0; x < g.width(); ++x)
                    ASSERT_EQ(inflated.blocked(x, y), bruteForceBlocked(g, x, y, r))
                        << "r=" << r << " cell (" << x << "," << y << ")";
        }
}

TEST(Inflation, SingleObstacleDiscHasExpectedArea)
{
    fleet::OccupancyGrid g(21, 21);
    g.setBlocked(10, 10, true);
    // Cells whose centre lies within r of the obstacle's square, counted by hand: r = 0.4 -> the cell itself;
    // 0.5 -> and its 4 neighbours (0.5 away); 1 -> the 3 x 3 block (corners 0.71 away); 1.5 -> and (+-2, 0),
    // (0, +-2) (1.5 away), not (2, 1) (1.58); 2 -> and the 8 cells (2, 1)-like, not (2, 2) (2.12) or (3, 0) (2.5).
    auto area = [&](double r) { return fleet::inflate(g, r).cellCount() - fleet::inflate(g, r).freeCount(); };
    EXPECT_EQ(area(0.4), 1);
    EXPECT_EQ(area(0.5), 5);
    EXPECT_EQ(area(1.0), 9);
    EXPECT_EQ(area(1.5), 13);
    EXPECT_EQ(area(2.0), 21);
}

TEST(Inflation, RejectsNegativeRadius)
{
    fleet::OccupancyGrid g(3, 3);
    EXPECT_THROW(fleet::inflate(g, -1.0), std::invalid_argument);
}
