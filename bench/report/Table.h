#ifndef FLEET_BENCH_REPORT_TABLE_
#define FLEET_BENCH_REPORT_TABLE_

#include <string>
#include <vector>

#include "bench/report/PolicyBenchmark.h"

namespace fleet
{
    /** \brief Sample statistics of one metric for one policy: mean, sample standard deviation (n - 1 in the
        denominator) and the two-sided 95% confidence interval of the mean from Student's t distribution,
        mean +- t_{0.975, n-1} s / sqrt(n). sd and the interval are NaN when n < 2; everything is NaN for n = 0. */
    struct Summary
    {
        int n{0};
        double mean{0.0};
        double sd{0.0};
        double lo{0.0};
        double hi{0.0};
    };

    Summary summarize(const std::vector<double> &values);

    /** \brief summarize() for counts (contacts, tasks, misses, steps): the same mean and sd, but the 95% interval
        of the mean is the percentile bootstrap (the 2.5th and 97.5th percentiles of the means of 10,000
        resamples with replacement, drawn from a generator with a fixed seed, so the interval is reproducible).
        A resample mean lies between the smallest and largest value, so the interval never leaves the observed
        range: it never goes below 0 for a count, where mean +- t s / sqrt(n) does for rare events. */
    Summary summarizeCount(const std::vector<double> &values);

    /** \brief Regularized incomplete beta function I_x(a, b) (continued fraction, modified Lentz). */
    double incompleteBeta(double a, double b, double x);
    /** \brief CDF of Student's t distribution with \e dof degrees of freedom. */
    double studentTCdf(double t, double dof);
    /** \brief Quantile of Student's t: the t with studentTCdf(t, dof) = p (bisection on the CDF). */
    double studentTQuantile(double p, double dof);

    /** \brief One row of Table I: a label and, per policy, the values of the completed runs. */
    struct MetricSamples
    {
        std::string label;  ///< "Total Utility"
        std::string key;    ///< file-name and log key: "total_utility"
        std::string unit;   ///< axis label unit, may be empty
        int decimals{2};
        bool count{false};  ///< an integer metric: its interval is summarizeCount()'s
        std::vector<std::vector<double>> perPolicy;
    };

    /** \brief The rows of Table I from benchmark runs: the metrics of metricTable() with a Table I label (Tasks
        Completed, Total Utility, ..., Finish step over the episodes that resolved every task, Deadline misses), then
        Offline optimum and Fraction of optimum (episodes with an optimum), then, with \e timing, the wall-clock
        metrics (planning time; not reproducible). Only completed runs and present values contribute. */
    std::vector<MetricSamples> tableRows(const std::vector<std::string> &policies,
                                         const std::vector<BenchmarkRun> &runs, bool timing);

    /** \brief "mean ± sd [lo, hi]" with \e decimals digits; "n/a" parts for n < 2, "-" for n = 0. */
    std::string formatCell(const Summary &s, int decimals);

    /** \brief Table I as Markdown: one row per metric, one column per policy, each cell formatCell() of the
        completed runs, with "(n=k)" when a cell has fewer samples than the policy had runs. */
    std::string markdownTable(const std::vector<std::string> &policies, const std::vector<MetricSamples> &rows,
                              const std::vector<int> &runsPerPolicy);

    /** \brief Per policy other than \e baseline, its total utility minus the baseline's on the same episode
        (episodes where both completed): one Markdown list line each with formatCell() of the differences and how
        often the policy was higher or equal; empty when \e baseline is not among \e policies. */
    std::string pairedUtilityDifferences(const std::vector<std::string> &policies,
                                         const std::vector<BenchmarkRun> &runs, const std::string &baseline);

    /** \brief In how many episodes (with an offline optimum) the optimum lies below "every task served", the sum
        of p_j u_j over all tasks, and formatCell() of their ratio: one line, empty without an optimum. */
    std::string optimumHeadroom(const std::vector<BenchmarkRun> &runs);

    /** \brief The whole `fleet bench` table: a heading line, the Markdown table of tableRows(), the optimum's
        headroom (optimumHeadroom()), the paired differences of total utility against greedy and greedy-feasible
        (those that ran), and a line per policy whose runs crashed or timed out. */
    std::string benchmarkTable(const std::string &title, const std::vector<std::string> &policies,
                               const std::vector<BenchmarkRun> &runs, bool timing);
}  // namespace fleet

#endif
