#ifndef FLEET_BENCH_REPORT_MAPFSUMMARY_
#define FLEET_BENCH_REPORT_MAPFSUMMARY_

#include <limits>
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
