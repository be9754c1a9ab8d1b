#ifndef FLEET_BENCH_REPORT_FLEETBENCHMARK_
#define FLEET_BENCH_REPORT_FLEETBENCHMARK_

#include <memory>
#include <ostream>
#include <string>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "fleet/Version.h"

namespace fleet
{
    /** \brief ompl::tools::Benchmark whose log starts with `fleet version X+COMMIT` (FLEET_VERSION_FULL: the
        version and the git commit it was built from) instead of OMPL's version line
        (Debian's OMPL_VERSION is empty, docs/benchmark-logs.md §3); everything else is OMPL's writer, so
        ompl_benchmark_statistics reads the log as any other. */
    class FleetBenchmark : public ompl::tools::Benchmark
    {
    public:
        using ompl::tools::Benchmark::Benchmark;

        bool saveResultsToStream(std::ostream &out) const override
        {
            std::ostringstream buf;
            if (!ompl::tools::Benchmark::saveResultsToStream(buf))
                return false;
            const std::string s = buf.str();
            out << "fleet version " << FLEET_VERSION_FULL << s.substr(s.find('\n'));
            return true;
        }
    };

    namespace detail
    {
        /** ompl::tools::Benchmark wants a SimpleSetup to describe; a log assembled from records has none, so it
            owns a trivial one. The first base of FleetBenchmarkLog, so that it exists before Benchmark stores it. */
        struct TrivialSetupHolder
        {
            ompl::geometric::SimpleSetup setup_{std::make_shared<ompl::base::RealVectorStateSpace>(1)};
        };
    }  // namespace detail

    /** \brief A benchmark log filled by fleet rather than by Benchmark::benchmark() (policy runs, or the runs of
        several MAPF instances merged into one experiment), written by OMPL's writer with fleet's version line. */
    class FleetBenchmarkLog : private detail::TrivialSetupHolder, public FleetBenchmark
    {
    public:
        explicit FleetBenchmarkLog(const std::string &name) : TrivialSetupHolder(), FleetBenchmark(setup_, name)
        {
        }

        ompl::tools::Benchmark::CompleteExperiment &experiment()
        {
            return exp_;
        }
    };
}  // namespace fleet

#endif
