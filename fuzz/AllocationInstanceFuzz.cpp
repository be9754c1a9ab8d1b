// Fuzz target: an allocation instance YAML file (allocation/io/InstanceYaml), through its text entry point.
#include "allocation/io/InstanceYaml.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fleet::fuzz::expectSuccessOrInputError(
        "fuzz.yaml", [&] { fleet::allocation::parseInstance(fleet::fuzz::text(data, size), "fuzz.yaml", "."); });
    return 0;
}
