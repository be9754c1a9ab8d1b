#ifndef FLEET_BENCH_REPORT_SCALEPLOT_
#define FLEET_BENCH_REPORT_SCALEPLOT_

#include <string>
#include <vector>

namespace fleet
{
    /** \brief One metric of a scale campaign (`fleet bench --robots N,N,...`): per policy, its mean at each robot
        count (NaN where no run completed). */
    struct ScaleSeries
    {
        std::string label;                           ///< e.g. "Throughput (tasks/min)"
        std::string key;                             ///< the metric's key, the file name
        std::vector<std::vector<double>> perPolicy;  ///< [policy][count]
    };

    /** \brief Draws one line chart PNG: the robot counts evenly spaced along x (labelled with the counts), one
        line with markers per policy, a legend. Throws InputError when the file cannot be written. */
    void drawScalePlot(const std::string &path, const std::string &title, const std::vector<int> &counts,
                       const std::vector<std::string> &policies, const ScaleSeries &series);

    /** \brief One chart per series into \e directory (created if missing) as `scale_<key>.png`; returns the paths. */
    std::vector<std::string> writeScalePlots(const std::string &directory, const std::vector<int> &counts,
                                             const std::vector<std::string> &policies,
                                             const std::vector<ScaleSeries> &series, const std::string &subtitle);
}  // namespace fleet

#endif
