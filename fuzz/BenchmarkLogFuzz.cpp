// Fuzz target: an OMPL benchmark log as `fleet bench --log` writes it (bench/report/PolicyBenchmark).
#include "bench/report/PolicyBenchmark.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = fleet::fuzz::writeScratch("bench.log", fleet::fuzz::text(data, size));
    fleet::fuzz::expectSuccessOrInputError(path, [&] { fleet::readBenchmarkLogs({path}); });
    return 0;
}
