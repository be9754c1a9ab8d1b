#ifndef FLEET_CORE_METRICTABLE_
#define FLEET_CORE_METRICTABLE_

#include <string>
#include <vector>

#include "core/Metrics.h"

namespace fleet
{
    /** \brief How a metric is stored and written: an int member ("INTEGER" in the benchmark log) or a double
        member ("REAL"). */
    enum class MetricType
    {
        Integer,
        Real
    };

    /** \brief One metric of EpisodeMetrics, as every output names and formats it: the JSON of `fleet run`, its
        text table, the OMPL benchmark log (written and read back) and Table I of `fleet bench` all iterate
        metricTable(), so adding a metric is one member of EpisodeMetrics and one row of the table.

        A metric may have no value in an episode (it is \e optional): an int member is then negative (finish_step
        -1: some task was still open), a double member is not finite (mean_nees NaN: no covariance). An absent
        value is NULL in the log, left out of Table I, and printed as \e absentText in the text table. */
    struct MetricDefinition
    {
        std::string key;        ///< JSON key and log property name: "total_utility"
        std::string formerKey;  ///< the name older logs use for the same metric (read back as this one); may be empty
        MetricType type{MetricType::Real};
        std::string unit;            ///< unit of the value (box-plot axis): "utility"
        std::string runLabel;        ///< row of `fleet run`'s text table: "total utility (U_tot)"
        int runDecimals{2};          ///< digits after the point in the text table (reals)
        std::string tableLabel;      ///< row of Table I ("Total Utility"); empty: not in Table I
        int tableDecimals{2};        ///< digits after the point in Table I
        bool reproducible{true};     ///< false for wall-clock figures: written only when timing is asked for
        std::string absentText;      ///< text-table cell for an absent value; empty: the metric always has a value
        bool outOfTaskCount{false};  ///< text table shows "value / number of tasks"
        int EpisodeMetrics::*integer{nullptr};  ///< the member, when type is Integer
        double EpisodeMetrics::*real{nullptr};  ///< the member, when type is Real

        /** \brief "total_utility REAL": the property name and type of the benchmark log. */
        std::string logKey() const;
        /** \brief The same for formerKey (empty when there is none). */
        std::string formerLogKey() const;
        /** \brief Whether the metric can be absent (absentText is set). */
        bool optional() const
        {
            return !absentText.empty();
        }
        /** \brief The member's value as a double. */
        double value(const EpisodeMetrics &m) const;
        /** \brief False when an optional metric has no value in \e m (negative int, non-finite double). */
        bool present(const EpisodeMetrics &m) const;
        /** \brief Sets the member (an int member takes \e v converted to int). */
        void set(EpisodeMetrics &m, double v) const;
        /** \brief Marks an optional metric as absent (-1 or NaN); other metrics get their default of
            EpisodeMetrics{}. */
        void setAbsent(EpisodeMetrics &m) const;
    };

    /** \brief Every metric of EpisodeMetrics, in the order of `fleet run`'s JSON and text table; Table I takes
        the rows with a tableLabel in the same order. */
    const std::vector<MetricDefinition> &metricTable();

    /** \brief The definition with this key, nullptr when there is none. */
    const MetricDefinition *findMetric(const std::string &key);
}  // namespace fleet

#endif
