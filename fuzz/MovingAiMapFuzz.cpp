// Fuzz target: a MovingAI .map file (core/io/MovingAiMap).
#include <sstream>

#include "core/io/MapIO.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fleet::fuzz::expectSuccessOrInputError("fuzz.map",
                                           [&]
                                           {
                                               std::istringstream in(fleet::fuzz::text(data, size));
                                               fleet::parseMovingAiMap(in, "fuzz.map");
                                           });
    return 0;
}
