// Fuzz target: a ROS map_server YAML file (core/io/RosMap) naming a small PGM beside it.
#include "core/io/MapIO.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string image = fleet::fuzz::writeScratch("map.pgm", "P2\n3 2\n255\n0 255 128\n255 0 255\n");
    const std::string path = fleet::fuzz::writeScratch("fuzz.yaml", fleet::fuzz::text(data, size));
    // The message names the YAML, or the image the YAML names (the one written above or any other file).
    fleet::fuzz::expectSuccessOrInputError("",
                                           [&]
                                           {
                                               fleet::MapInfo info;
                                               fleet::readRosMap(path, &info);
                                           });
    return 0;
}
