#ifndef FLEET_ALLOCATION_ALLOCATIONPROBLEM_
#define FLEET_ALLOCATION_ALLOCATIONPROBLEM_

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/Grid.h"
#include "core/Task.h"

namespace fleet
{
    class TravelTimes;

    namespace allocation
    {
        /** \brief A robot as the allocator sees it: where it will be free and from when (a busy robot is planned
            from the end of its committed work, docs/scoba.md §2). */
        struct RobotStart
        {
            int id{0};
            Cell cell;
            double ready{0.0};  ///< time at which the robot is free at \e cell
        };

        /** \brief One point of the per-leg travel-time distribution: with probability \e probability a leg of
            nominal duration tau takes scale * tau. */
        struct TravelOutcome
        {
            double probability{1.0};
            double scale{1.0};
        };

        /** \brief Travel-time uncertainty model. Every leg (robot to task, task to task) independently takes
            scale_k * tau with probability q_k; the deterministic model is the single point (1, 1). Scales are
            positive, probabilities positive and summing to 1. The points are kept sorted by scale. */
        class TravelModel
        {
        public:
            /** \brief The deterministic model of paper §III-A: every leg takes its nominal time. */
            static TravelModel deterministic();
            /** \brief A discrete distribution; throws InputError("uncertainty", ...) on bad points. */
            static TravelModel discrete(std::vector<TravelOutcome> outcomes);

            const std::vector<TravelOutcome> &outcomes() const
            {
                return outcomes_;
            }
            bool isDeterministic() const
            {
                return outcomes_.size() == 1 && outcomes_[0].scale == 1.0;
            }
            /** \brief Smallest scale: the fastest any leg can be, used by the admissible bounds. */
            double fastestScale() const
            {
                return outcomes_.front().scale;
            }
            /** \brief The outcome used for nominal plans: the scale nearest to 1 (ties: the smaller scale). */
            std::size_t nominalIndex() const;

        private:
            std::vector<TravelOutcome> outcomes_{{1.0, 1.0}};
        };

        /** \brief One planning epoch of the allocation problem of paper §II-C / §III-A: robots with start cells
            and ready times, tasks T_j = (p_j, r_j, d_j, Delta_j, u_j) with success probability p_j, nominal travel
            times, and the travel-time uncertainty model. Service starts at max(r_j, arrival) and must finish by
            d_j; a task is served by at most one robot and counts once; the objective is the expected total
            utility.

            Robots and tasks are stored sorted by id, so every index-based tie-break of the allocators is an
            id-based one and results do not depend on the input order. Unreachable legs have infinite time.

            Beyond the paper's model (both default to it): a robot-specific success probability p_ij, and the
            failure-reveal duration Delta^f_j <= Delta_j after which a failed attempt frees the robot
            (docs/scoba.md §3.1). */
        class AllocationProblem
        {
        public:
            static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

            /** \brief \e robotToTask is robots x tasks, \e taskToTask tasks x tasks (seconds), both in the order
                of \e robots and \e tasks as given. Throws InputError on duplicate ids, negative durations or
                times, deadline before release, success outside [0, 1] or matrix sizes that do not match. */
            AllocationProblem(std::vector<RobotStart> robots, std::vector<Task> tasks,
                              std::vector<std::vector<double>> robotToTask, std::vector<std::vector<double>> taskToTask,
                              TravelModel model = TravelModel::deterministic(), double now = 0.0);

            /** \brief Travel times from the map's distance fields (\e travel, eq. 17); unreachable legs are
                infinite. This is the constructor the execution loop uses at each replanning event with the open
                (uncommitted) tasks; robot ready times earlier than \e now are raised to \e now. */
            static AllocationProblem fromTravelTimes(const std::vector<RobotStart> &robots,
                                                     const std::vector<Task> &tasks, const TravelTimes &travel,
                                                     TravelModel model = TravelModel::deterministic(),
                                                     double now = 0.0);

            std::size_t robotCount() const
            {
                return robots_.size();
            }
            std::size_t taskCount() const
            {
                return tasks_.size();
            }
            const RobotStart &robot(std::size_t i) const
            {
                return robots_[i];
            }
            const Task &task(std::size_t j) const
            {
                return tasks_[j];
            }
            /** \brief The time robot \e i can start working: max(ready, now). */
            double robotStartTime(std::size_t i) const;
            double robotToTask(std::size_t i, std::size_t j) const
            {
                return robotToTask_[i][j];
            }
            double taskToTask(std::size_t a, std::size_t b) const
            {
                return taskToTask_[a][b];
            }
            /** \brief p_ij: probability that robot \e i succeeds at task \e j when it serves it on time. */
            double success(std::size_t i, std::size_t j) const
            {
                return successOverride_.empty() ? tasks_[j].success : successOverride_[i][j];
            }
            bool hasRobotSpecificSuccess() const
            {
                return !successOverride_.empty();
            }
            /** \brief Delta^f_j: time after the start at which a failed attempt frees the robot. */
            double failureDuration(std::size_t j) const
            {
                return failureDuration_[j];
            }
            const TravelModel &model() const
            {
                return model_;
            }
            double now() const
            {
                return now_;
            }
            /** \brief True when the nominal times obey the triangle inequality (always for map distances), which
                lets the bounds use the direct leg; otherwise they use the fastest leg into a task from anywhere. */
            bool metric() const
            {
                return metric_;
            }
            /** \brief Fastest nominal leg into task \e j from any robot or other task (for non-metric bounds). */
            double fastestInto(std::size_t j) const
            {
                return fastestInto_[j];
            }
            /** \brief True when every attempt frees the robot at the same place and time whatever its outcome:
                deterministic travel and Delta^f = Delta. Policies are then single routes (docs/scoba.md §3.5). */
            bool deterministicLimit() const;

            /** \brief Index of the robot / task with this id, or -1. */
            int robotIndex(int id) const;
            int taskIndex(int id) const;

            /** \brief The id as the instance gave it: a name set with setRobotName(), else the integer id. */
            std::string robotName(std::size_t i) const;
            std::string taskName(std::size_t j) const;
            /** \brief True when robot \e i / task \e j has a textual name (its integer id is internal). */
            bool robotNamed(std::size_t i) const
            {
                return i < robotNames_.size() && !robotNames_[i].empty();
            }
            bool taskNamed(std::size_t j) const
            {
                return j < taskNames_.size() && !taskNames_[j].empty();
            }
            /** \brief Gives robot index \e i / task index \e j a textual name (non-empty). */
            void setRobotName(std::size_t i, std::string name);
            void setTaskName(std::size_t j, std::string name);

            /** \brief Sets u_j of task index \e j (>= 0), e.g. to price tasks (allocation/LagrangianBound.h). */
            void setUtility(std::size_t j, double utility);

            /** \brief Sets p_ij for robot index \e i and task index \e j (others keep p_j). */
            void setSuccess(std::size_t i, std::size_t j, double p);
            /** \brief Sets Delta^f_j, 0 <= Delta^f_j <= Delta_j. */
            void setFailureDuration(std::size_t j, double seconds);

        private:
            /** Whether the constructor checks the triangle inequality (O(tasks^2 (tasks + robots))), or the times
                are shortest-path distances over one graph at one speed and obey it by construction. */
            enum class MetricCheck
            {
                Check,
                ByConstruction
            };
            AllocationProblem(std::vector<RobotStart> robots, std::vector<Task> tasks,
                              std::vector<std::vector<double>> robotToTask, std::vector<std::vector<double>> taskToTask,
                              TravelModel model, double now, MetricCheck check);
            void validate() const;
            void analyseMetric(MetricCheck check);

            std::vector<RobotStart> robots_;
            std::vector<Task> tasks_;
            std::vector<std::vector<double>> robotToTask_;
            std::vector<std::vector<double>> taskToTask_;
            std::vector<std::vector<double>> successOverride_;
            std::vector<double> failureDuration_;
            std::vector<std::string> robotNames_, taskNames_;  ///< empty entry: the integer id is the name
            std::vector<double> fastestInto_;
            TravelModel model_;
            double now_{0.0};
            bool metric_{true};
        };
    }  // namespace allocation
}  // namespace fleet

#endif
