// Fuzz target: a scenario YAML file (core/Scenario) with its estimation section (estimation/EstimationConfig).
#include "core/Scenario.h"
#include "estimation/EstimationConfig.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fleet::fuzz::expectSuccessOrInputError("fuzz.yaml",
                                           [&]
                                           {
                                               const fleet::Scenario sc = fleet::parseScenario(
                                                   fleet::fuzz::text(data, size), "fuzz.yaml", ".");
                                               if (sc.estimation)
                                                   fleet::estimation::fromYaml(sc.estimation, sc.source);
                                           });
    return 0;
}
