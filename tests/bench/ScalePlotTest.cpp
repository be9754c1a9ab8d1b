// The scale charts of `fleet bench --robots N,N,...` (bench/report/ScalePlot.h): one PNG per metric, each policy's
// markers drawn in its colour where the page geometry puts them (computed here from the plot area's margins, not
// from the plotting code), and nothing drawn for a robot count without a completed run.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <limits>

#include "bench/report/Figure.h"
#include "bench/report/ScalePlot.h"
#include "tests/support/TestData.h"

using namespace fleet;

namespace
{
    /** The pixel at (x, y) as (r, g, b) in 0..255 (ARGB32, opaque). */
    void pixel(cairo_surface_t *s, int x, int y, int &r, int &g, int &b)
    {
        const unsigned char *px = cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s) + 4 * x;
        b = px[0];
        g = px[1];
        r = px[2];
    }

    bool colourNear(cairo_surface_t *s, int x, int y, int policy)
    {
        double r, g, b;
        robotColour(policy, r, g, b);
        int pr, pg, pb;
        pixel(s, x, y, pr, pg, pb);
        return std::abs(pr - r * 255) < 40 && std::abs(pg - g * 255) < 40 && std::abs(pb - b * 255) < 40;
    }
}  // namespace

TEST(ScalePlot, MarkersWhereTheGeometryPutsThemAndGapsWhereNoRunCompleted)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Two counts; values 1..3 over both policies: the axis spans [1 - 0.12, 3 + 0.12] (6 % room each side).
    ScaleSeries throughput{"Throughput (tasks/min)", "throughput_per_minute", {{1.0, 3.0}, {2.0, nan}}};
    const std::string dir = test::tempDir("scaleplots") + "/plots";
    const auto paths = writeScalePlots(dir, {50, 100}, {"a", "b"}, {throughput}, "test");
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0], dir + "/scale_throughput_per_minute.png");
    cairo_surface_t *s = cairo_image_surface_create_from_png(paths[0].c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(s), 760);
    EXPECT_EQ(cairo_image_surface_get_height(s), 480);
    // Plot area x in [86, 736], y in [56, 416]; two slots of 325 px: counts at x = 248.5 and 573.5.
    const auto y = [](double v) { return static_cast<int>(std::lround(56 + 360 * (3.12 - v) / 2.24)); };
    EXPECT_TRUE(colourNear(s, 248, y(1.0), 0));
    EXPECT_TRUE(colourNear(s, 573, y(3.0), 0));
    EXPECT_TRUE(colourNear(s, 248, y(2.0), 1));
    // Policy b has no value at 100 robots: no marker there, and its line does not continue.
    int r, g, b;
    pixel(s, 573, y(2.0), r, g, b);
    EXPECT_TRUE(r > 200 && g > 200 && b > 200) << r << " " << g << " " << b;
    pixel(s, 420, y(2.0), r, g, b);
    EXPECT_TRUE(r > 200 && g > 200 && b > 200) << r << " " << g << " " << b;
    cairo_surface_destroy(s);
}
