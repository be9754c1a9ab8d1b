#ifndef FLEET_BENCH_REPORT_OMPLLOG_
#define FLEET_BENCH_REPORT_OMPLLOG_

#include <map>
#include <string>
#include <vector>

namespace fleet
{
    /** \brief One planner's block of an OMPL benchmark log: its name and its runs ("name TYPE" -> value each),
        with the line each run is on. Progress properties are read past, not kept. */
    struct OmplLogPlanner
    {
        std::string name;
        std::vector<std::map<std::string, std::string>> runs;
        std::vector<int> runLines;
    };

    /** \brief What fleet reads back from an OMPL benchmark log written with fleet's version line
        (bench/report/FleetBenchmark.h; the grammar of docs/benchmark-logs.md). */
    struct OmplLog
    {
        std::string path;
        std::string version;     ///< line 1 after "fleet version "
        std::string experiment;  ///< the name after "Experiment "
        int experimentLine{2};
        std::map<std::string, std::string> properties;  ///< experiment properties, "name TYPE" -> value
        std::map<std::string, int> propertyLines;
        std::string timeLimit;  ///< the number of "<n> seconds per run"
        std::string runCount;   ///< the number of "<n> runs per planner"
        std::vector<OmplLogPlanner> planners;

        /** \brief Throws InputError("<path>:<line>", what). */
        [[noreturn]] void fail(int line, const std::string &what) const;
    };

    /** \brief Reads the log at \e path. Throws InputError naming the file and line on a file that cannot be read,
        on a first line other than 'fleet version X' and on anything else that breaks the grammar. */
    OmplLog readOmplLog(const std::string &path);
}  // namespace fleet

#endif
