// Inflation against a brute-force oracle: a cell is blocked in G~ iff some obstacle centre lies within r.
#include <gtest/gtest.h>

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
                if (g.blocked(ox, oy) && double(ox - x) * (ox - x) + double(oy - y) * (oy - y) <= r * r)
                    return true;
        return false;
    }
}  // namespace

TEST(Inflation, MatchesBruteForceDiscOnRandomGrids)
{
    std::mt19937 rng(7);
    for (double r : {0.0, 0.4, 1.0, 1.2, 1.5, 2.0, 2.3, 3.0, 4.49})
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
    // Lattice points within radius: r=1 -> 5, r=1.5 -> 9, r=2 -> 13 (Gauss circle problem values).
    EXPECT_EQ(fleet::inflate(g, 1.0).cellCount() - fleet::inflate(g, 1.0).freeCount(), 5);
    EXPECT_EQ(fleet::inflate(g, 1.5).cellCount() - fleet::inflate(g, 1.5).freeCount(), 9);
    EXPECT_EQ(fleet::inflate(g, 2.0).cellCount() - fleet::inflate(g, 2.0).freeCount(), 13);
}

TEST(Inflation, RejectsNegativeRadius)
{
    fleet::OccupancyGrid g(3, 3);
    EXPECT_THROW(fleet::inflate(g, -1.0), std::invalid_argument);
}
