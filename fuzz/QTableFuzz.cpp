// Fuzz target: a Q-table file (allocation/qlearning/QTable).
#include "allocation/qlearning/QTable.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = fleet::fuzz::writeScratch("q_table.txt", fleet::fuzz::text(data, size));
    fleet::fuzz::expectSuccessOrInputError(path, [&] { fleet::qlearning::QTable::load(path); });
    return 0;
}
