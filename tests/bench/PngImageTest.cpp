// ROS map images in PNG through cairo's decoder: the same grid as the PGM of the same pixels, colour and alpha as
// map_server reads them, undecodable files refused by name. The PNGs are written by hand (stored deflate).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "bench/cli/PngImage.h"
#include "core/Error.h"
#include "core/io/MapIO.h"
#include "tests/support/TestData.h"

using fleet::test::expectInputError;

namespace
{
    std::string dir()
    {
        static const std::string d = fleet::test::tempDir("pngimage");
        return d;
    }

    std::string file(const std::string &name, const std::string &text)
    {
        return fleet::test::writeFile(dir() + "/" + name, text);
    }

    std::string pgmP5(int w, int h, const std::string &pixels)
    {
        return "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" + pixels;
    }

    std::uint32_t crc32(const std::string &bytes)
    {
        std::uint32_t c = 0xffffffffu;
        for (const char ch : bytes)
        {
            c ^= static_cast<unsigned char>(ch);
            for (int k = 0; k < 8; ++k)
                c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
        }
        return c ^ 0xffffffffu;
    }

    std::string be32(std::uint32_t v)
    {
        return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    }

    /** A PNG of \e w x \e h pixels of \e channels bytes (colour type: 0 grey, 4 grey+alpha, 2 RGB, 6 RGBA),
        written by hand: filter 0 rows in one stored (uncompressed) deflate block. */
    std::string png(int w, int h, int colourType, int channels, const std::string &pixels)
    {
        std::string raw;
        for (int y = 0; y < h; ++y)
            raw += '\0' +
                   pixels.substr(static_cast<std::size_t>(y * w * channels), static_cast<std::size_t>(w * channels));
        std::uint32_t a = 1, b = 0;
        for (const char ch : raw)
        {
            a = (a + static_cast<unsigned char>(ch)) % 65521u;
            b = (b + a) % 65521u;
        }
        const auto n = static_cast<std::uint16_t>(raw.size());
        const std::string zlib = std::string("\x78\x01\x01", 3) + char(n & 0xff) + char(n >> 8) + char(~n & 0xff) +
                                 char((~n >> 8) & 0xff) + raw + be32((b << 16) | a);
        auto chunk = [](const std::string &kind, const std::string &data)
        { return be32(static_cast<std::uint32_t>(data.size())) + kind + data + be32(crc32(kind + data)); };
        const std::string ihdr = be32(static_cast<std::uint32_t>(w)) + be32(static_cast<std::uint32_t>(h)) + char(8) +
                                 char(colourType) + std::string(3, '\0');
        return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", zlib) + chunk("IEND", "");
    }

    std::string ros(const std::string &name, const std::string &image, const std::string &extra)
    {
        return file(name, "image: " + image + "\nresolution: 0.05\norigin: [0, 0, 0]\n" + extra);
    }

    /** Installs the decoder the fleet command installs. */
    class PngImage : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            fleet::setPngDecoder(fleet::cli::decodePngWithCairo);
        }
        void TearDown() override
        {
            fleet::setPngDecoder(nullptr);
        }
    };
}  // namespace

TEST_F(PngImage, PngAndPgmOfTheShippedRoomGiveTheSameGrid)
{
    fleet::MapInfo pgmInfo, pngInfo;
    const auto pgm = fleet::readRosMap(fleet::test::sourcePath("data/ros/warehouse-room.yaml"), &pgmInfo);
    const auto pngGrid = fleet::readRosMap(fleet::test::sourcePath("data/ros/warehouse-room-png.yaml"), &pngInfo);
    ASSERT_EQ(pngGrid.width(), pgm.width());
    ASSERT_EQ(pngGrid.height(), pgm.height());
    for (int i = 0; i < pgm.cellCount(); ++i)
        ASSERT_EQ(pgm.blocked(pgm.cellAt(i)), pngGrid.blocked(pgm.cellAt(i))) << "cell " << i;
    EXPECT_EQ(pngInfo.unknownCells, 300);
    EXPECT_EQ(pngInfo.unknownCells, pgmInfo.unknownCells);
    EXPECT_GT(pgm.freeCount(), 0);
    EXPECT_LT(pgm.freeCount(), pgm.cellCount());
}

TEST_F(PngImage, ColourAndAlphaThroughCairo)
{
    // RGBA pixels: black, white, mid grey (trinary unknown), white half transparent, and a colour pixel whose
    // mean (255 + 255 + 0) / 3 = 170 gives p = 0.33 (unknown).
    const std::string rgba = {char(0),   char(0),   char(0),   char(255), char(255), char(255), char(255),
                              char(255), char(150), char(150), char(150), char(255), char(255), char(255),
                              char(255), char(128), char(255), char(255), char(0),   char(255)};
    file("c.png", png(5, 1, 6, 4, rgba));
    fleet::MapInfo info;
    const auto trinary = fleet::readRosMap(ros("c.yaml", "c.png", ""), &info, fleet::UnknownSpace::Free);
    EXPECT_TRUE(trinary.blocked(0, 0));
    EXPECT_FALSE(trinary.blocked(1, 0));
    EXPECT_EQ(info.unknownCells, 2);  // the grey and the yellow pixel; half-transparent white is free in trinary
    EXPECT_FALSE(trinary.blocked(3, 0));
    const auto scale = fleet::readRosMap(ros("cs.yaml", "c.png", "mode: scale\n"), &info);
    EXPECT_EQ(info.unknownCells, 1);  // only the half-transparent pixel
    EXPECT_TRUE(scale.blocked(3, 0));
    EXPECT_TRUE(scale.blocked(2, 0));  // partly occupied
    EXPECT_FALSE(scale.blocked(1, 0));

    // An 8-bit grey PNG reads like the PGM of the same pixels.
    const std::string grey = {char(0), char(254), char(205), char(150)};
    file("g.png", png(4, 1, 0, 1, grey));
    file("g.pgm", pgmP5(4, 1, grey));
    const auto a = fleet::readPng(dir() + "/g.png");
    const auto b = fleet::readPgm(dir() + "/g.pgm");
    for (int x = 0; x < 4; ++x)
        EXPECT_EQ(a.blocked(x, 0), b.blocked(x, 0)) << x;

    file("bad.png", "not a png at all");
    expectInputError([] { fleet::readRosMap(ros("bad.yaml", "bad.png", "")); }, {"bad.png", "cannot decode PNG image"});
    expectInputError([] { fleet::readRosMap(ros("none.yaml", "none.png", "")); }, {"none.png", "cannot open"});
}
