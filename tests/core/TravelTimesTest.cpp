// BFS travel times against an independent A* (written here), unreachable cells, and the per-source cache.
#include <gtest/gtest.h>

#include <queue>
#include <random>

#include "core/TravelTimes.h"
#include "core/io/MapIO.h"
#include "tests/support/TestData.h"

namespace
{
    /** Textbook A* with a Manhattan heuristic, sharing no code with DistanceField. Returns -1 if unreachable. */
    int referenceAStar(const fleet::OccupancyGrid &g, fleet::Cell s, fleet::Cell t)
    {
        if (g.blocked(s) || g.blocked(t))
            return -1;
        using Item = std::pair<int, int>;  // f, index
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
        std::vector<int> gCost(static_cast<std::size_t>(g.width() * g.height()), INT32_MAX);
        auto h = [&](int x, int y) { return std::abs(x - t.x) + std::abs(y - t.y); };
        gCost[static_cast<std::size_t>(s.y * g.width() + s.x)] = 0;
        open.push({h(s.x, s.y), s.y * g.width() + s.x});
        const int dx[] = {0, 0, 1, -1}, dy[] = {1, -1, 0, 0};
        while (!open.empty())
        {
            const auto [f, idx] = open.top();
            open.pop();
            const int x = idx % g.width(), y = idx / g.width();
            const int gc = gCost[static_cast<std::size_t>(idx)];
            if (f > gc + h(x, y))
                continue;
            if (x == t.x && y == t.y)
                return gc;
            for (int k = 0; k < 4; ++k)
            {
                const int nx = x + dx[k], ny = y + dy[k];
                if (nx < 0 || ny < 0 || nx >= g.width() || ny >= g.height() || g.blocked(nx, ny))
                    continue;
                const auto ni = static_cast<std::size_t>(ny * g.width() + nx);
                if (gc + 1 < gCost[ni])
                {
                    gCost[ni] = gc + 1;
                    open.push({gc + 1 + h(nx, ny), static_cast<int>(ni)});
                }
            }
        }
        return -1;
    }

    fleet::Cell randomFree(const fleet::OccupancyGrid &g, std::mt19937 &rng)
    {
        std::uniform_int_distribution<int> X(0, g.width() - 1), Y(0, g.height() - 1);
        while (true)
        {
            const fleet::Cell c{X(rng), Y(rng)};
            if (g.free(c))
                return c;
        }
    }
}  // namespace

TEST(TravelTimes, BfsDistancesEqualAStarOnRealMaps)
{
    std::mt19937 rng(3);
    for (const char *name : {"room-32-32-4.map", "maze-32-32-2.map", "warehouse-10-20-10-2-1.map"})
    {
        const auto g = fleet::readMovingAiMap(fleet::test::movingAiPath(std::string("maps/") + name));
        fleet::TravelTimes tt(g, 2.0);
        for (int k = 0; k < 40; ++k)
        {
            const auto a = randomFree(g, rng), b = randomFree(g, rng);
            const int expected = referenceAStar(g, a, b);
            ASSERT_EQ(tt.steps(a, b), expected) << name;
            if (expected >= 0)
            {
                ASSERT_DOUBLE_EQ(*tt.seconds(a, b), expected / 2.0);
            }
        }
    }
}

TEST(TravelTimes, ReportsUnreachableAndCachesOneFieldPerSource)
{
    // Two rooms separated by a wall.
    fleet::OccupancyGrid g(5, 3);
    for (int y = 0; y < 3; ++y)
        g.setBlocked(2, y, true);
    fleet::TravelTimes tt(g, 1.0);
    EXPECT_FALSE(tt.seconds({0, 0}, {4, 0}).has_value());
    EXPECT_EQ(tt.steps({0, 0}, {4, 0}), fleet::DistanceField::kUnreachable);
    EXPECT_FALSE(tt.seconds({0, 0}, {2, 1}).has_value());  // blocked target
    EXPECT_EQ(*tt.seconds({0, 0}, {1, 2}), 3.0);
    EXPECT_EQ(tt.cachedSources(), 1u);
    tt.seconds({4, 2}, {3, 0});
    EXPECT_EQ(tt.cachedSources(), 2u);
    tt.seconds({0, 0}, {0, 2});
    EXPECT_EQ(tt.cachedSources(), 2u);
}

TEST(TravelTimes, NeighbourIndicesAreTheFreeNeighboursInTheirOrder)
{
    // Random grids, narrow ones included, so that every edge and corner of a grid is met.
    std::mt19937_64 rng(5);
    for (int k = 0; k < 50; ++k)
    {
        const int w = std::uniform_int_distribution<int>(1, 9)(rng), h = std::uniform_int_distribution<int>(1, 9)(rng);
        fleet::OccupancyGrid g(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                g.setBlocked(x, y, std::bernoulli_distribution(0.3)(rng));
        for (int i = 0; i < g.cellCount(); ++i)
        {
            fleet::Cell cells[4];
            int indices[4];
            const int n = g.freeNeighbours(g.cellAt(i), cells);
            ASSERT_EQ(g.freeNeighbourIndices(i, indices), n) << "grid " << k << ", cell " << i;
            for (int q = 0; q < n; ++q)
                EXPECT_EQ(indices[q], g.index(cells[q])) << "grid " << k << ", cell " << i;
        }
    }
}
