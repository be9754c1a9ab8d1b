// Map readers on good files and on every bad-input class the readers reject.
#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.h"
#include "core/io/MapIO.h"
#include "tests/support/TestData.h"

using fleet::InputError;
using fleet::OccupancyGrid;

using fleet::test::expectInputError;

namespace
{
    std::string dir()
    {
        static const std::string d = fleet::test::tempDir("mapio");
        return d;
    }

    std::string file(const std::string &name, const std::string &text)
    {
        return fleet::test::writeFile(dir() + "/" + name, text);
    }
}  // namespace

TEST(MovingAiMap, ReadsTheSharedBenchmarkMapsWithTheirDimensions)
{
    const auto g = fleet::readMovingAiMap(fleet::test::movingAiPath("maps/warehouse-10-20-10-2-1.map"));
    EXPECT_EQ(g.width(), 161);
    EXPECT_EQ(g.height(), 63);
    const auto e = fleet::readMovingAiMap(fleet::test::movingAiPath("maps/empty-8-8.map"));
    EXPECT_EQ(e.width(), 8);
    EXPECT_EQ(e.freeCount(), 64);
}

TEST(MovingAiMap, ParsesCharactersAndOrientation)
{
    // Height before width, as MovingAI writes them; row 0 is the top.
    const auto g = fleet::readMovingAiMap(file("small.map", "type octile\nheight 2\nwidth 4\nmap\n.@GT\nSO.W\n"));
    ASSERT_EQ(g.width(), 4);
    ASSERT_EQ(g.height(), 2);
    const bool expected[2][4] = {{false, true, false, true}, {false, true, false, true}};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_EQ(g.blocked(x, y), expected[y][x]) << x << "," << y;
}

TEST(MovingAiMap, AcceptsCrLfLineEndings)
{
    const auto g = fleet::readMovingAiMap(file("crlf.map", "type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n"));
    EXPECT_TRUE(g.blocked(1, 0));
}

TEST(MovingAiMap, RejectsEveryBadInputClassWithFileAndLine)
{
    expectInputError([] { fleet::readMovingAiMap(dir() + "/missing.map"); }, {"missing.map", "cannot open"});
    expectInputError([] { fleet::readMovingAiMap(file("h1.map", "type grid\nheight 1\nwidth 1\nmap\n.\n")); },
                     {"h1.map:1", "octile"});
    expectInputError([] { fleet::readMovingAiMap(file("h2.map", "type octile\nheight x\nwidth 1\nmap\n.\n")); },
                     {"h2.map:2", "height"});
    expectInputError([] { fleet::readMovingAiMap(file("h3.map", "type octile\nwidth 1\nmap\n.\n")); },
                     {"h3.map", "height"});
    expectInputError([] { fleet::readMovingAiMap(file("rows.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n")); },
                     {"rows.map", "2 rows", "3"});
    expectInputError([] { fleet::readMovingAiMap(file("extra.map", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n")); },
                     {"extra.map:6", "more rows"});
    expectInputError([] { fleet::readMovingAiMap(file("len.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")); },
                     {"len.map:6", "2 characters", "width 3"});
    expectInputError([] { fleet::readMovingAiMap(file("char.map", "type octile\nheight 1\nwidth 3\nmap\n.x.\n")); },
                     {"char.map:5:2", "'x'"});
    expectInputError([] { fleet::readMovingAiMap(file("big.map", "type octile\nheight 900000\nwidth 900000\nmap\n")); },
                     {"big.map:2", "outside"});
    expectInputError([] { fleet::readMovingAiMap(file("zero.map", "type octile\nheight 0\nwidth 4\nmap\n")); },
                     {"zero.map:2"});
    expectInputError([] { fleet::readMovingAiMap(file("area.map", "type octile\nheight 20000\nwidth 20000\nmap\n")); },
                     {"area.map", "larger than"});
}

TEST(AsciiMap, RoundTripsThroughTheWriter)
{
    OccupancyGrid g(5, 3);
    g.setBlocked(0, 0, true);
    g.setBlocked(4, 2, true);
    g.setBlocked(2, 1, true);
    std::ostringstream out;
    fleet::writeAsciiMap(out, g);
    const auto back = fleet::readAsciiMap(file("round.grid", "# a comment\n" + out.str()));
    EXPECT_TRUE(back == g);
}

TEST(AsciiMap, RejectsBadFiles)
{
    expectInputError([] { fleet::readAsciiMap(file("a1.grid", "grid 2 2\n..\n..\n")); }, {"a1.grid:1", "fleet-grid"});
    expectInputError([] { fleet::readAsciiMap(file("a2.grid", "fleet-grid 2 2\n..\n.\n")); },
                     {"a2.grid:3", "1 characters"});
    expectInputError([] { fleet::readAsciiMap(file("a3.grid", "fleet-grid 2 2\n..\n.?\n")); }, {"a3.grid:3:2", "'?'"});
    expectInputError([] { fleet::readAsciiMap(file("a4.grid", "fleet-grid 2 3\n..\n..\n")); }, {"a4.grid", "2 rows"});
    expectInputError([] { fleet::readAsciiMap(file("a5.grid", "fleet-grid 0 3\n")); }, {"a5.grid:1", "absurd"});
}

namespace
{
    std::string pgmP5(int w, int h, const std::string &pixels)
    {
        return "P5\n# made by a test\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" + pixels;
    }
}  // namespace

TEST(RosMap, ThresholdsPixelsAndReadsMetadata)
{
    // Pixels: 0 = black (occupied), 254 = white (free), 205 = unknown grey (p = 0.196... -> not free).
    const std::string pixels = {char(0), char(254), char(205), char(254)};
    file("m.pgm", pgmP5(2, 2, pixels));
    const auto yaml = file("m.yaml",
                           "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    fleet::MapInfo info;
    const auto g = fleet::readRosMap(yaml, &info);
    EXPECT_DOUBLE_EQ(info.resolution, 0.05);
    EXPECT_DOUBLE_EQ(info.originX, -1.0);
    EXPECT_DOUBLE_EQ(info.originY, 2.0);
    EXPECT_TRUE(g.blocked(0, 0));
    EXPECT_FALSE(g.blocked(1, 0));
    EXPECT_TRUE(g.blocked(0, 1));  // unknown is not free
    EXPECT_FALSE(g.blocked(1, 1));

    // negate: 1 inverts the meaning of the grey levels.
    const auto yamlNeg = file("n.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n");
    const auto n = fleet::readRosMap(yamlNeg);
    EXPECT_FALSE(n.blocked(0, 0));
    EXPECT_TRUE(n.blocked(1, 0));
}

TEST(RosMap, ReadsAsciiPgm)
{
    file("a.pgm", "P2\n3 1\n255\n0 255 128\n");
    const auto g = fleet::readPgm(dir() + "/a.pgm");
    EXPECT_TRUE(g.blocked(0, 0));
    EXPECT_FALSE(g.blocked(1, 0));
    EXPECT_TRUE(g.blocked(2, 0));
}

TEST(RosMap, RejectsTruncatedOrMismatchedImagesAndBadYaml)
{
    file("short.pgm", pgmP5(3, 3, std::string(5, char(254))));
    expectInputError([] { fleet::readPgm(dir() + "/short.pgm"); }, {"short.pgm", "truncated"});
    file("long.pgm", pgmP5(2, 2, std::string(7, char(254))));
    expectInputError([] { fleet::readPgm(dir() + "/long.pgm"); }, {"long.pgm", "beyond"});
    file("magic.pgm", "P6\n1 1\n255\n...");
    expectInputError([] { fleet::readPgm(dir() + "/magic.pgm"); }, {"magic.pgm", "P6"});
    file("p2short.pgm", "P2\n2 2\n255\n0 0 0\n");
    expectInputError([] { fleet::readPgm(dir() + "/p2short.pgm"); }, {"p2short.pgm", "truncated"});
    file("ok.pgm", pgmP5(1, 1, std::string(1, char(254))));
    expectInputError([] { fleet::readRosMap(file("r1.yaml", "image: ok.pgm\norigin: [0, 0, 0]\n")); },
                     {"r1.yaml", "resolution"});
    expectInputError([] { fleet::readRosMap(file("r2.yaml", "image: ok.pgm\nresolution: -2\norigin: [0, 0, 0]\n")); },
                     {"r2.yaml:2: resolution: must be in [0.0001, 100], got -2"});
    expectInputError([] { fleet::readRosMap(file("r6.yaml", "image: ok.pgm\nresolution: .inf\norigin: [0, 0, 0]\n")); },
                     {"r6.yaml:2: resolution: expected a finite number, got '.inf'"});
    expectInputError([] { fleet::readRosMap(file("r7.yaml", "image: ok.pgm\nresolution: 1\norigin: [.nan, 0, 0]\n")); },
                     {"r7.yaml:3: origin[0]: expected a finite number, got '.nan'"});
    expectInputError(
        [] { fleet::readRosMap(file("r8.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: [raw]\n")); },
        {"r8.yaml:4: mode: expected one of trinary, scale, raw, got a list"});
    expectInputError(
        [] { fleet::readRosMap(file("r9.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\n")); },
        {"r9.yaml:4: negate"});
    expectInputError([] { fleet::readRosMap(file("r3.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0]\n")); },
                     {"r3.yaml", "origin"});
    expectInputError([]
                     { fleet::readRosMap(file("r4.yaml", "image: nothere.pgm\nresolution: 1\norigin: [0, 0, 0]\n")); },
                     {"nothere.pgm", "cannot open"});
    expectInputError([] { fleet::readRosMap(file("r5.yaml", "image: [ok.pgm\n")); }, {"r5.yaml", "YAML"});
}

TEST(ReadMap, DispatchesOnExtension)
{
    EXPECT_EQ(fleet::readMap(fleet::test::movingAiPath("maps/empty-8-8.map")).width(), 8);
    expectInputError([] { fleet::readMap(file("x.bmp", "")); }, {"x.bmp", "unknown map format"});
}

TEST(RosMap, MetricPointsFallInTheHandComputedCells)
{
    // 0.05 m/cell, lower-left pixel at (-1, -0.5) m, 100 rows: column floor((x + 1) / 0.05), row from the bottom
    // floor((y + 0.5) / 0.05), grid row 99 - that.
    fleet::MapInfo info;
    info.metric = true;
    info.resolution = 0.05;
    info.originX = -1.0;
    info.originY = -0.5;
    EXPECT_EQ(fleet::metricCell(info, 100, -0.5, 4.0), (fleet::Cell{10, 9}));       // 0.5 / 0.05 = 10, 4.5 / 0.05 = 90
    EXPECT_EQ(fleet::metricCell(info, 100, 0.0, 0.0), (fleet::Cell{20, 89}));       // 20 and 10 from the bottom
    EXPECT_EQ(fleet::metricCell(info, 100, -0.951, -0.451), (fleet::Cell{0, 99}));  // 0.98 and 0.98: the corner
    EXPECT_EQ(fleet::metricCell(info, 100, -1.001, 0.0).x, -1);                     // left of the map
    EXPECT_EQ(fleet::metricCell(info, 100, 0.0, 4.5).y, -1);                        // above the top row
    // Boundaries: 0.15 / 0.05 is 2.9999999999999996 in doubles, yet the point lies on cell 3's edge.
    EXPECT_EQ(fleet::metricCellIndex(0.15, 0.0, 0.05), 3);
    EXPECT_EQ(fleet::metricCellIndex(0.1499, 0.0, 0.05), 2);
    EXPECT_EQ(fleet::metricCellIndex(-0.05, 0.0, 0.05), -1);
}

namespace
{
    std::string ros(const std::string &name, const std::string &image, const std::string &extra)
    {
        return file(name, "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\n" + extra);
    }
}  // namespace

TEST(RosMap, TheShippedRoomHasTheLayoutOfItsScript)
{
    fleet::MapInfo info;
    const auto pgm = fleet::readRosMap(fleet::test::sourcePath("data/ros/warehouse-room.yaml"), &info);
    ASSERT_EQ(pgm.width(), 160);
    ASSERT_EQ(pgm.height(), 100);
    // The layout of make-warehouse-room.py: walls, a rack, the dock, the unexplored corner (20 x 15 pixels).
    EXPECT_TRUE(pgm.blocked(0, 0));
    EXPECT_TRUE(pgm.blocked(30, 20));
    EXPECT_FALSE(pgm.blocked(10, 9));
    EXPECT_TRUE(pgm.blocked(140, 5));
    EXPECT_EQ(info.unknownCells, 300);
    EXPECT_TRUE(info.metric);
    EXPECT_DOUBLE_EQ(info.resolution, 0.05);
    EXPECT_DOUBLE_EQ(info.originX, -1.0);
    EXPECT_DOUBLE_EQ(info.originY, -0.5);
    // Free cells: 160 x 100 minus the walls (two rows of 160 at the top and the bottom, two columns of 96 at either
    // side), 3 racks of 1000, 2 pillars of 16, the corner's 300 and its two walls (34 + 44, sharing 4).
    const int blocked = 4 * 160 + 4 * 96 + 3000 + 32 + 300 + 34 + 44 - 4;
    EXPECT_EQ(pgm.freeCount(), 160 * 100 - blocked);
    const auto freeCorner =
        fleet::readRosMap(fleet::test::sourcePath("data/ros/warehouse-room.yaml"), nullptr, fleet::UnknownSpace::Free);
    EXPECT_FALSE(freeCorner.blocked(140, 5));
    EXPECT_EQ(freeCorner.freeCount(), pgm.freeCount() + 300);
}

TEST(RosMap, PngNeedsTheInstalledDecoder)
{
    // core links no image library: without a decoder (the fleet command installs cairo's) a PNG is refused, and
    // a header claiming a huge image is refused before any decoder would allocate it.
    expectInputError([] { fleet::readRosMap(fleet::test::sourcePath("data/ros/warehouse-room-png.yaml")); },
                     {"warehouse-room.png: PNG images are decoded through cairo"});
    std::string wide = "\x89PNG\r\n\x1a\n";
    wide += std::string("\0\0\0\x0dIHDR\0\0\x75\x30\0\0\0\x01", 16) + std::string(9, '\0');
    file("wide.png", wide);
    expectInputError([] { fleet::readPng(dir() + "/wide.png"); },
                     {"wide.png: PNG header: absurd dimensions 30000 x 1"});
}

TEST(RosMap, UnknownCellsFollowTheRuleAndAreCounted)
{
    // 0 occupied, 254 free, 205 unknown (p = 0.196...), 150 unknown (p = 0.41).
    file("u.pgm", pgmP5(4, 1, {char(0), char(254), char(205), char(150)}));
    const auto yaml = ros("u.yaml", "u.pgm", "");
    fleet::MapInfo info;
    const auto occupied = fleet::readRosMap(yaml, &info);
    EXPECT_EQ(info.unknownCells, 2);
    EXPECT_EQ(info.unknown, fleet::UnknownSpace::Occupied);
    EXPECT_EQ(occupied.freeCount(), 1);
    EXPECT_FALSE(occupied.blocked(1, 0));
    const auto freed = fleet::readRosMap(yaml, &info, fleet::UnknownSpace::Free);
    EXPECT_EQ(info.unknownCells, 2);
    EXPECT_TRUE(freed.blocked(0, 0));
    EXPECT_FALSE(freed.blocked(2, 0));
    EXPECT_FALSE(freed.blocked(3, 0));
}

TEST(RosMap, ModesReadPixelsAsMapServerDocumentsThem)
{
    // scale: between the thresholds is partly occupied (blocked), not unknown; only transparency is unknown.
    file("s.pgm", pgmP5(3, 1, {char(0), char(254), char(150)}));
    fleet::MapInfo info;
    const auto scale = fleet::readRosMap(ros("s.yaml", "s.pgm", "mode: scale\n"), &info, fleet::UnknownSpace::Free);
    EXPECT_EQ(info.unknownCells, 0);
    EXPECT_TRUE(scale.blocked(2, 0));
    const auto trinary = fleet::readRosMap(ros("t.yaml", "s.pgm", "mode: trinary\n"), &info, fleet::UnknownSpace::Free);
    EXPECT_EQ(info.unknownCells, 1);
    EXPECT_FALSE(trinary.blocked(2, 0));
    // raw: the value is the occupancy in percent; above 100 (255, map_server's -1) unknown.
    file("r.pgm", pgmP5(5, 1, {char(0), char(10), char(50), char(100), char(255)}));
    const auto raw = fleet::readRosMap(ros("raw.yaml", "r.pgm", "mode: raw\n"), &info, fleet::UnknownSpace::Free);
    EXPECT_EQ(info.unknownCells, 1);
    EXPECT_FALSE(raw.blocked(0, 0));  // 0 % < free_thresh
    EXPECT_FALSE(raw.blocked(1, 0));  // 10 % < 19.6 %
    EXPECT_TRUE(raw.blocked(2, 0));   // 50 %: between the thresholds, partly occupied
    EXPECT_TRUE(raw.blocked(3, 0));   // 100 %
    EXPECT_FALSE(raw.blocked(4, 0));  // unknown, made free
    // negate inverts the grey level first: 0 becomes 255 (free), 254 becomes 1 (occupied).
    const auto negated = fleet::readRosMap(ros("n2.yaml", "s.pgm", "negate: 1\n"));
    EXPECT_FALSE(negated.blocked(0, 0));
    EXPECT_TRUE(negated.blocked(1, 0));
}

TEST(RosMap, CoarseCellsAreBlockedWhenAnyPixelIsAndCountFromTheLowerLeft)
{
    // 5 x 5 pixels, one blocked pixel at (4, 0) (top right) and one at (0, 4) (bottom left); factor 2 gives
    // 3 x 3 cells counted from the bottom-left pixel: column c covers pixels 2c, 2c+1, row r from the bottom
    // covers pixel rows 4 - 2r, 3 - 2r, and the top row and right column reach past the image (blocked).
    fleet::OccupancyGrid fine(5, 5);
    fine.setBlocked(4, 0, true);
    fine.setBlocked(0, 4, true);
    const fleet::OccupancyGrid coarse = fleet::coarsenGrid(fine, 2);
    ASSERT_EQ(coarse.width(), 3);
    ASSERT_EQ(coarse.height(), 3);
    const bool expected[3][3] = {{true, true, true},    // grid row 0: pixel rows 0 and -1 (outside)
                                 {false, false, true},  // pixel rows 1, 2; column 2 reaches pixel column 5
                                 {true, false, true}};  // pixel rows 3, 4: (0, 4) blocked
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x)
            EXPECT_EQ(coarse.blocked(x, y), expected[y][x]) << x << ", " << y;
    EXPECT_EQ(fleet::coarsenGrid(fine, 1).cellCount(), 25);
    EXPECT_EQ(fleet::cellSizeFactor(0.5, 0.05), 10);
    EXPECT_EQ(fleet::cellSizeFactor(0.15, 0.05), 3);  // 2.9999999999999996 counts as 3
    EXPECT_EQ(fleet::cellSizeFactor(0.05, 0.05), 1);
    EXPECT_EQ(fleet::cellSizeFactor(0.12, 0.05), 0);
    EXPECT_EQ(fleet::cellSizeFactor(0.02, 0.05), 0);
}
