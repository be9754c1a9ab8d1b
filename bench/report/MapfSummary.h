#ifndef FLEET_BENCH_REPORT_MAPFSUMMARY_
#define FLEET_BENCH_REPORT_MAPFSUMMARY_

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace fleet
{
    /** \brief One run of a MAPF benchmark: which planner configuration, on how many agents, whether it returned
        a plan that passed the independent check, its wall-clock time, its sum of costs and the instance's lower
        bound (the sum of the agents' shortest-path lengths). */
    struct MapfRunRecord
    {
        std::string planner;
        int agents{0};
        bool solved{false};
        double time{0.0};
        double sumOfCosts{std::numeric_limits<double>::quiet_NaN()};  ///< NaN unless solved
        double lowerBound{0.0};
    };

    /** \brief The record of one run of a `fleet mapf-bench` log from its properties ("name TYPE" -> value, as
        the post-run event of the benchmark writes them); OMPL's "geometric_" prefix is dropped from \e planner.
        Throws std::logic_error on a value that is not a number. */
    MapfRunRecord mapfRunRecord(const std::string &planner, const std::map<std::string, std::string> &run);

    /** \brief The runs of `fleet mapf-bench` logs read back (several logs: parts of one suite). */
    struct MapfLogContents
    {
        std::string experiment;               ///< the experiment (scenario) name
        std::string mapFile;                  ///< map_file of the first log
        std::string timeLimit;                ///< seconds per run, as written
        std::vector<std::string> versions;    ///< distinct fleet versions, in order of first log
        std::vector<std::string> incomplete;  ///< logs of interrupted or stopped suites
        std::vector<MapfRunRecord> runs;      ///< in file order
    };

    /** \brief Reads logs written by `fleet mapf-bench` back into runs, for the summary table and plot of a suite
        from its logs. Throws InputError naming the file and line on anything else (a policy log among them),
        on logs of different suites (another experiment name, map or scenario content, time limit or any other
        experiment property but the file paths and the agent counts), and on a log given twice. */
    MapfLogContents readMapfBenchmarkLogs(const std::vector<std::string> &paths);

    /** \brief One (planner, agent count) cell of the summary. */
    struct MapfSummaryRow
    {
        std::string planner;
        int agents{0};
        int runs{0};
        int solved{0};
        double successRate{0.0};  ///< solved / runs
        /** \brief Mean wall-clock time over every run (an unsolved run counts with the time it took, at most
            the time limit), so a planner that fails fast does not look faster than one that succeeds. */
        double meanTime{0.0};
        /** \brief Mean of sum of costs / lower bound over the solved runs; NaN when none is solved. */
        double meanSocRatio{std::numeric_limits<double>::quiet_NaN()};
    };

    /** \brief The rows in planner order (order of first appearance), agent counts ascending within a planner. */
    std::vector<MapfSummaryRow> summarizeMapfRuns(const std::vector<MapfRunRecord> &runs);

    /** \brief The summary as a Markdown table: planner, agents, runs, success rate, mean time (s), SoC / LB. */
    std::string mapfSummaryTable(const std::string &title, const std::vector<MapfSummaryRow> &rows);

    /** \brief Three panels against the number of agents, one line per planner: success rate, mean time and
        mean SoC / lower bound (points without a solved run are left out). PNG, SVG or PDF by the extension of
        \e path; throws InputError when it cannot be written. */
    void drawMapfSummaryPlot(const std::string &path, const std::string &title,
                             const std::vector<MapfSummaryRow> &rows);
}  // namespace fleet

#endif
