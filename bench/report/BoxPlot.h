#ifndef FLEET_BENCH_REPORT_BOXPLOT_
#define FLEET_BENCH_REPORT_BOXPLOT_

#include <string>
#include <vector>

#include "bench/report/Table.h"

namespace fleet
{
    /** \brief Tukey's five numbers of a sample: quartiles by linear interpolation between order statistics
        (q(p) at rank p (n - 1)), whiskers at the most extreme values within 1.5 IQR of the box, and the values
        beyond them. */
    struct BoxStats
    {
        int n{0};
        double q1{0}, median{0}, q3{0};
        double whiskerLow{0}, whiskerHigh{0};
        double mean{0};
        std::vector<double> outliers;
    };

    BoxStats boxStats(std::vector<double> values);

    /** \brief Draws one box plot PNG: one box per policy side by side, the mean as a diamond, outliers as
        dots, title and axis labels. Throws InputError when the file cannot be written. */
    void drawBoxPlot(const std::string &path, const std::string &title, const std::string &yLabel,
                     const std::vector<std::string> &policies, const std::vector<std::vector<double>> &samples);

    /** \brief One box plot per row into \e directory (created if missing) as `<key>.png`; returns the paths. */
    std::vector<std::string> writeBoxPlots(const std::string &directory, const std::vector<std::string> &policies,
                                           const std::vector<MetricSamples> &rows, const std::string &subtitle);
}  // namespace fleet

#endif
