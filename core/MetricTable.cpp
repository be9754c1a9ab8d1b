#include "core/MetricTable.h"

#include <cmath>
#include <limits>

namespace fleet
{
    namespace
    {
        /** Builds one row: the member, key, unit and text-table label, then the optional parts. */
        struct Row
        {
            MetricDefinition d;

            Row(int EpisodeMetrics::*member, const char *key, const char *unit, const char *runLabel)
            {
                d.key = key;
                d.type = MetricType::Integer;
                d.unit = unit;
                d.runLabel = runLabel;
                d.runDecimals = 0;
                d.integer = member;
            }
            Row(double EpisodeMetrics::*member, const char *key, const char *unit, const char *runLabel,
                int runDecimals)
            {
                d.key = key;
                d.type = MetricType::Real;
                d.unit = unit;
                d.runLabel = runLabel;
                d.runDecimals = runDecimals;
                d.real = member;
            }
            /** A row of Table I with this label and precision. */
            Row &table(const char *label, int decimals)
            {
                d.tableLabel = label;
                d.tableDecimals = decimals;
                return *this;
            }
            /** An optional metric and the text-table cell for its absence. */
            Row &absent(const char *text)
            {
                d.absentText = text;
                return *this;
            }
            Row &wallClock()
            {
                d.reproducible = false;
                return *this;
            }
            /** Older logs name the metric \e key. */
            Row &formerly(const char *key)
            {
                d.formerKey = key;
                return *this;
            }
            Row &outOfTaskCount()
            {
                d.outOfTaskCount = true;
                return *this;
            }
        };

        /** Absent text of metrics that logs written before them lack (NULL there, not 0). */
        constexpr const char *kNotInOlderLogs = "- (not recorded)";

        std::vector<MetricDefinition> build()
        {
            using M = EpisodeMetrics;
            const Row rows[] = {
                Row(&M::tasksCompleted, "tasks_completed", "tasks", "tasks completed (C)")
                    .table("Tasks Completed", 2)
                    .outOfTaskCount(),
                Row(&M::totalUtility, "total_utility", "utility", "total utility (U_tot)", 2).table("Total Utility", 1),
                Row(&M::distance, "distance", "cells", "distance travelled (D)", 2).table("Total Distance", 1),
                Row(&M::collisionEvents, "collision_events", "events", "collision events (pairs)")
                    .table("Collisions (events)", 2),
                Row(&M::collisionSteps, "collision_steps", "robot pairs x steps", "collision steps (paper's count)")
                    .table("Collisions (steps)", 2),
                Row(&M::utilityPerDistance, "utility_per_distance", "utility per cell", "utility / distance (eta_d)", 3)
                    .table("Utility/Distance", 3),
                Row(&M::utilityPerStep, "utility_per_step", "utility per step", "utility / step (eta_s)", 4)
                    .table("Utility/Step", 4),
                Row(&M::steps, "steps", "steps", "steps"),
                Row(&M::finishStep, "finish_step", "step", "finish step")
                    .table("Finish step", 1)
                    .absent("- (not all tasks resolved)"),
                Row(&M::deadlineMisses, "deadline_misses", "tasks", "deadline misses").table("Deadline misses", 2),
                Row(&M::tasksFailed, "tasks_failed", "tasks", "failed services (success draw)"),
                Row(&M::obstacleHits, "obstacle_contacts", "steps", "obstacle contacts (steps)")
                    .table("Obstacle contacts (reverted steps)", 2)
                    .formerly("obstacle_hits"),
                Row(&M::separationHolds, "separation_holds", "robot-steps", "separation holds (robot-steps)")
                    .absent(kNotInOlderLogs),
                Row(&M::recentres, "recentres", "events", "returns to line (shelves)").absent(kNotInOlderLogs),
                Row(&M::replans, "replans", "events", "replanning events"),
                Row(&M::plannerFallbacks, "planner_fallbacks", "events", "planner fallbacks")
                    .table("Planner fallbacks (events)", 2),
                Row(&M::budgetWallOverruns, "budget_wall_overruns", "events", "wall-clock budget cuts")
                    .absent(kNotInOlderLogs),
                Row(&M::allocationBudgetCuts, "allocation_budget_cuts", "events", "allocation budget cuts")
                    .absent(kNotInOlderLogs),
                Row(&M::positionRmse, "position_rmse", "cells", "position RMSE (cells)", 4),
                Row(&M::headingRmse, "heading_rmse", "rad", "heading RMSE (rad)", 4),
                Row(&M::meanNees, "mean_nees", "", "mean NEES (3-D)", 3).absent("- (estimation off)"),
                Row(&M::throughputPerMinute, "throughput_per_minute", "tasks per minute", "throughput (tasks / min)", 3)
                    .table("Throughput (tasks/min)", 3)
                    .absent(kNotInOlderLogs),
                Row(&M::utilityPerMinute, "utility_per_minute", "utility per minute", "utility / min", 2)
                    .table("Utility/min", 2)
                    .absent(kNotInOlderLogs),
                Row(&M::openTasksAtEnd, "open_tasks_at_end", "tasks", "tasks open at the end")
                    .table("Open tasks at end", 2)
                    .absent(kNotInOlderLogs),
                Row(&M::planningTime, "planning_time", "s", "planning time (s)", 4)
                    .table("Planning time (s)", 4)
                    .wallClock(),
                Row(&M::planningTimeMean, "planning_time_mean", "s", "planning / event, mean (s)", 5)
                    .table("Planning time/event, mean (s)", 5)
                    .absent(kNotInOlderLogs)
                    .wallClock(),
                Row(&M::planningTimeP95, "planning_time_p95", "s", "planning / event, p95 (s)", 5)
                    .table("Planning time/event, p95 (s)", 5)
                    .absent(kNotInOlderLogs)
                    .wallClock(),
                Row(&M::planningTimeMax, "planning_time_max", "s", "planning / event, max (s)", 5)
                    .table("Planning time/event, max (s)", 5)
                    .absent(kNotInOlderLogs)
                    .wallClock(),
                Row(&M::realtimeFactor, "realtime_factor", "simulated s per wall s", "real-time factor", 2)
                    .table("Real-time factor", 2)
                    .absent(kNotInOlderLogs)
                    .wallClock(),
            };
            std::vector<MetricDefinition> table;
            for (const Row &r : rows)
                table.push_back(r.d);
            return table;
        }
    }  // namespace

    std::string MetricDefinition::logKey() const
    {
        return key + (type == MetricType::Integer ? " INTEGER" : " REAL");
    }

    std::string MetricDefinition::formerLogKey() const
    {
        return formerKey.empty() ? std::string() : formerKey + (type == MetricType::Integer ? " INTEGER" : " REAL");
    }

    double MetricDefinition::value(const EpisodeMetrics &m) const
    {
        return type == MetricType::Integer ? static_cast<double>(m.*integer) : m.*real;
    }

    bool MetricDefinition::present(const EpisodeMetrics &m) const
    {
        if (!optional())
            return true;
        return type == MetricType::Integer ? m.*integer >= 0 : std::isfinite(m.*real);
    }

    void MetricDefinition::set(EpisodeMetrics &m, double v) const
    {
        if (type == MetricType::Integer)
            m.*integer = static_cast<int>(v);
        else
            m.*real = v;
    }

    void MetricDefinition::setAbsent(EpisodeMetrics &m) const
    {
        const EpisodeMetrics defaults;
        if (type == MetricType::Integer)
            m.*integer = optional() ? -1 : defaults.*integer;
        else
            m.*real = optional() ? std::numeric_limits<double>::quiet_NaN() : defaults.*real;
    }

    const std::vector<MetricDefinition> &metricTable()
    {
        static const std::vector<MetricDefinition> table = build();
        return table;
    }

    const MetricDefinition *findMetric(const std::string &key)
    {
        for (const MetricDefinition &d : metricTable())
            if (d.key == key)
                return &d;
        return nullptr;
    }
}  // namespace fleet
