// The one input-file opener: regular files read whole and exactly; directories, FIFOs, devices and files over the
// size cap refused by name; messages kept on one line.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/io/MapIO.h"
#include "tests/support/TestData.h"

using fleet::test::expectInputError;

namespace
{
    std::string dir()
    {
        static const std::string d = fleet::test::tempDir("inputfile");
        return d;
    }
}  // namespace

TEST(InputFile, ReadsARegularFileByteForByte)
{
    std::string bytes;
    for (int i = 0; i < 200000; ++i)
        bytes += static_cast<char>(i * 7 % 256);  // NUL and every other byte value, past one read buffer
    const std::string path = fleet::test::writeFile(dir() + "/bytes.bin", bytes);
    EXPECT_EQ(fleet::readInputFile(path), bytes);
    EXPECT_EQ(fleet::readInputFile(fleet::test::writeFile(dir() + "/empty.txt", "")), "");
}

TEST(InputFile, RefusesSpecialFilesByName)
{
    expectInputError([] { fleet::readInputFile(dir(), "map file"); },
                     {"inputfile", "cannot read map file: a directory, not a regular file"});
    expectInputError([] { fleet::readInputFile("/dev/zero", "PGM image"); },
                     {"/dev/zero: cannot read PGM image: a character device, not a regular file"});
    const std::string fifo = dir() + "/fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Refused without blocking (no writer is ever attached).
    expectInputError([&] { fleet::readInputFile(fifo); }, {"fifo: cannot read input file: a FIFO"});
    expectInputError([] { fleet::checkInputFile("/nonexistent/x.yaml"); },
                     {"/nonexistent/x.yaml: cannot open input file: No such file or directory"});
    expectInputError([] { fleet::readInputFile(""); }, {"no file named"});
}

TEST(InputFile, RefusesFilesOverTheCap)
{
    const std::string path = fleet::test::writeFile(dir() + "/eleven.txt", "0123456789\n");
    EXPECT_EQ(fleet::readInputFile(path, "log", 11), "0123456789\n");
    expectInputError([&] { fleet::readInputFile(path, "log", 10); },
                     {"eleven.txt: log is larger than the limit of 10 bytes (11 bytes)"});
}

TEST(InputFile, EveryMapReaderUsesIt)
{
    const std::string sub = dir() + "/maps.map";
    ::mkdir(sub.c_str(), 0700);
    expectInputError([&] { fleet::readMap(sub); }, {"maps.map: cannot read map file: a directory"});
    expectInputError([] { fleet::readPgm("/dev/zero"); }, {"/dev/zero: cannot read PGM image"});
    expectInputError([] { fleet::readRosMap("/dev/zero"); }, {"/dev/zero: cannot read file: a character device"});
}

TEST(OneLine, EscapesControlCharactersAndKeepsTheRest)
{
    EXPECT_EQ(fleet::oneLine(std::string("a\nb\tc\0d\x7f\xc3\xa9", 10)), "a\\nb\\tc\\x00d\\x7f\xc3\xa9");
    EXPECT_EQ(fleet::oneLine("plain: text"), "plain: text");
}
