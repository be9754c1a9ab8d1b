// Fuzz target: a PGM image (P2 or P5) as a ROS map names it (core/io/RosMap).
#include "core/io/MapIO.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fleet::fuzz::expectSuccessOrInputError(
        "fuzz.pgm",
        [&] { fleet::parsePgm(fleet::fuzz::text(data, size), "fuzz.pgm", fleet::PixelRule{size % 2 == 1}); });
    return 0;
}
