// Fuzz target: a MovingAI .scen file (core/io/MovingAiScenario), and the instance of its first agents on an
// empty map of the size the scenario names (when that size is small).
#include <sstream>

#include "core/io/MovingAiScenario.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fleet::fuzz::expectSuccessOrInputError(
        "fuzz.scen",
        [&]
        {
            std::istringstream in(fleet::fuzz::text(data, size));
            const auto agents = fleet::parseMovingAiScenario(in, "fuzz.scen");
            if (agents.empty() || agents[0].mapWidth > 64 || agents[0].mapHeight > 64 || agents[0].mapWidth < 1 ||
                agents[0].mapHeight < 1)
                return;
            const fleet::OccupancyGrid grid(agents[0].mapWidth, agents[0].mapHeight);
            fleet::scenarioInstance(agents, std::min<std::size_t>(agents.size(), 8), grid, "fuzz.scen");
        });
    return 0;
}
