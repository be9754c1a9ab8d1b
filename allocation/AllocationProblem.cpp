#include "allocation/AllocationProblem.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "core/Error.h"
#include "core/TravelTimes.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            std::string at(const char *list, std::size_t i)
            {
                return std::string(list) + "[" + std::to_string(i) + "]";
            }

            template <typename T>
            std::vector<std::size_t> orderById(const std::vector<T> &items)
            {
                std::vector<std::size_t> order(items.size());
                std::iota(order.begin(), order.end(), std::size_t{0});
                std::stable_sort(order.begin(), order.end(),
                                 [&](std::size_t a, std::size_t b) { return items[a].id < items[b].id; });
                return order;
            }
        }  // namespace

        TravelModel TravelModel::deterministic()
        {
            return TravelModel();
        }

        TravelModel TravelModel::discrete(std::vector<TravelOutcome> outcomes)
        {
            if (outcomes.empty())
                throw InputError("uncertainty", "a discrete model needs at least one outcome");
            double total = 0.0;
            for (std::size_t k = 0; k < outcomes.size(); ++k)
            {
                const auto &o = outcomes[k];
                if (!(o.probability > 0.0) || o.probability > 1.0)
                    throw InputError(at("uncertainty.outcomes", k), "probability must be in (0, 1]");
                if (!(o.scale > 0.0) || !std::isfinite(o.scale))
                    throw InputError(at("uncertainty.outcomes", k), "scale must be positive and finite");
                total += o.probability;
            }
            if (std::abs(total - 1.0) > 1e-9)
                throw InputError("uncertainty.outcomes", "probabilities sum to " + std::to_string(total) + ", not 1");
            std::stable_sort(outcomes.begin(), outcomes.end(),
                             [](const TravelOutcome &a, const TravelOutcome &b) { return a.scale < b.scale; });
            for (std::size_t k = 1; k < outcomes.size(); ++k)
                if (outcomes[k].scale == outcomes[k - 1].scale)
                    throw InputError("uncertainty.outcomes", "two outcomes have the same scale");
            TravelModel m;
            m.outcomes_ = std::move(outcomes);
            return m;
        }

        std::size_t TravelModel::nominalIndex() const
        {
            std::size_t best = 0;
            for (std::size_t k = 1; k < outcomes_.size(); ++k)
                if (std::abs(outcomes_[k].scale - 1.0) < std::abs(outcomes_[best].scale - 1.0))
                    best = k;
            return best;
        }

        AllocationProblem::AllocationProblem(std::vector<RobotStart> robots, std::vector<Task> tasks,
                                             std::vector<std::vector<double>> robotToTask,
                                             std::vector<std::vector<double>> taskToTask, TravelModel model, double now)
            : AllocationProblem(std::move(robots), std::move(tasks), std::move(robotToTask), std::move(taskToTask),
                                std::move(model), now, MetricCheck::Check)
        {
        }

        AllocationProblem::AllocationProblem(std::vector<RobotStart> robots, std::vector<Task> tasks,
                                             std::vector<std::vector<double>> robotToTask,
                                             std::vector<std::vector<double>> taskToTask, TravelModel model, double now,
                                             MetricCheck check)
            : model_(std::move(model)), now_(now)
        {
            robots_ = std::move(robots);
            tasks_ = std::move(tasks);
            robotToTask_ = std::move(robotToTask);
            taskToTask_ = std::move(taskToTask);
            validate();
            // Sort robots and tasks by id so that index order is id order everywhere downstream.
            const auto ro = orderById(robots_);
            const auto to = orderById(tasks_);
            std::vector<RobotStart> r;
            std::vector<Task> t;
            std::vector<std::vector<double>> rt(robots_.size(), std::vector<double>(tasks_.size()));
            std::vector<std::vector<double>> tt(tasks_.size(), std::vector<double>(tasks_.size()));
            for (std::size_t i = 0; i < ro.size(); ++i)
            {
                r.push_back(robots_[ro[i]]);
                for (std::size_t j = 0; j < to.size(); ++j)
                    rt[i][j] = robotToTask_[ro[i]][to[j]];
            }
            for (std::size_t a = 0; a < to.size(); ++a)
            {
                t.push_back(tasks_[to[a]]);
                for (std::size_t b = 0; b < to.size(); ++b)
                    tt[a][b] = taskToTask_[to[a]][to[b]];
            }
            robots_ = std::move(r);
            tasks_ = std::move(t);
            robotToTask_ = std::move(rt);
            taskToTask_ = std::move(tt);
            failureDuration_.resize(tasks_.size());
            for (std::size_t j = 0; j < tasks_.size(); ++j)
                failureDuration_[j] = tasks_[j].duration;
            analyseMetric(check);
        }

        void AllocationProblem::validate() const
        {
            if (!std::isfinite(now_))
                throw InputError("now", "must be finite");
            std::set<int> ids;
            for (std::size_t i = 0; i < robots_.size(); ++i)
            {
                if (!ids.insert(robots_[i].id).second)
                    throw InputError(at("robots", i), "duplicate robot id " + std::to_string(robots_[i].id));
                if (!std::isfinite(robots_[i].ready))
                    throw InputError(at("robots", i), "ready must be finite");
            }
            ids.clear();
            for (std::size_t j = 0; j < tasks_.size(); ++j)
            {
                const Task &t = tasks_[j];
                const std::string where = at("tasks", j);
                if (!ids.insert(t.id).second)
                    throw InputError(where, "duplicate task id " + std::to_string(t.id));
                if (!std::isfinite(t.release) || !std::isfinite(t.deadline))
                    throw InputError(where, "release and deadline must be finite");
                if (!(t.duration >= 0.0) || !std::isfinite(t.duration))
                    throw InputError(where, "duration must be >= 0");
                if (t.deadline < t.release)
                    throw InputError(where, "deadline before release");
                if (!(t.utility >= 0.0) || !std::isfinite(t.utility))
                    throw InputError(where, "utility must be >= 0");
                if (!(t.success >= 0.0 && t.success <= 1.0))
                    throw InputError(where, "success must be in [0, 1]");
            }
            if (robotToTask_.size() != robots_.size())
                throw InputError("travel.robot_to_task", "has " + std::to_string(robotToTask_.size()) + " rows for " +
                                                             std::to_string(robots_.size()) + " robots");
            if (taskToTask_.size() != tasks_.size())
                throw InputError("travel.task_to_task", "has " + std::to_string(taskToTask_.size()) + " rows for " +
                                                            std::to_string(tasks_.size()) + " tasks");
            auto checkRows = [&](const std::vector<std::vector<double>> &m, const char *name)
            {
                for (std::size_t r = 0; r < m.size(); ++r)
                {
                    if (m[r].size() != tasks_.size())
                        throw InputError(at(name, r), "has " + std::to_string(m[r].size()) + " entries for " +
                                                          std::to_string(tasks_.size()) + " tasks");
                    for (double v : m[r])
                        if (!(v >= 0.0))
                            throw InputError(at(name, r), "travel times must be >= 0");
                }
            };
            checkRows(robotToTask_, "travel.robot_to_task");
            checkRows(taskToTask_, "travel.task_to_task");
        }

        void AllocationProblem::analyseMetric(MetricCheck check)
        {
            const std::size_t m = tasks_.size();
            auto violates = [](double direct, double viaA, double viaB)
            {
                const double via = viaA + viaB;
                return direct > via + 1e-9 * (1.0 + std::abs(via));
            };
            metric_ = true;
            for (std::size_t b = 0; b < m && metric_ && check == MetricCheck::Check; ++b)
                for (std::size_t c = 0; c < m && metric_; ++c)
                {
                    for (std::size_t a = 0; a < m && metric_; ++a)
                        if (violates(taskToTask_[a][c], taskToTask_[a][b], taskToTask_[b][c]))
                            metric_ = false;
                    for (std::size_t i = 0; i < robots_.size() && metric_; ++i)
                        if (violates(robotToTask_[i][c], robotToTask_[i][b], taskToTask_[b][c]))
                            metric_ = false;
                }
            fastestInto_.assign(m, kUnreachable);
            for (std::size_t j = 0; j < m; ++j)
            {
                for (std::size_t i = 0; i < robots_.size(); ++i)
                    fastestInto_[j] = std::min(fastestInto_[j], robotToTask_[i][j]);
                for (std::size_t a = 0; a < m; ++a)
                    if (a != j)
                        fastestInto_[j] = std::min(fastestInto_[j], taskToTask_[a][j]);
            }
        }

        AllocationProblem AllocationProblem::fromTravelTimes(const std::vector<RobotStart> &robots,
                                                             const std::vector<Task> &tasks, const TravelTimes &travel,
                                                             TravelModel model, double now)
        {
            std::vector<std::vector<double>> rt(robots.size(), std::vector<double>(tasks.size(), kUnreachable));
            std::vector<std::vector<double>> tt(tasks.size(), std::vector<double>(tasks.size(), kUnreachable));
            for (std::size_t j = 0; j < tasks.size(); ++j)
            {
                // One distance field per task location, read backwards (4-connected BFS is symmetric).
                const DistanceField &field = travel.from(tasks[j].cell);
                const double speed = travel.nominalSpeed();
                for (std::size_t i = 0; i < robots.size(); ++i)
                    if (field.reachable(robots[i].cell))
                        rt[i][j] = field.steps(robots[i].cell) / speed;
                for (std::size_t a = 0; a < tasks.size(); ++a)
                    if (field.reachable(tasks[a].cell))
                        tt[a][j] = field.steps(tasks[a].cell) / speed;
            }
            // Shortest-path steps over one graph, at one speed: the triangle inequality holds by construction (up
            // to the rounding the check tolerates), so the cubic check is skipped; it was most of a 1,000-robot
            // event's allocation.
            return AllocationProblem(robots, tasks, std::move(rt), std::move(tt), std::move(model), now,
                                     MetricCheck::ByConstruction);
        }

        double AllocationProblem::robotStartTime(std::size_t i) const
        {
            return std::max(robots_[i].ready, now_);
        }

        bool AllocationProblem::deterministicLimit() const
        {
            if (!model_.isDeterministic())
                return false;
            for (std::size_t j = 0; j < tasks_.size(); ++j)
                if (failureDuration_[j] != tasks_[j].duration && tasks_[j].success < 1.0)
                    return false;
            if (hasRobotSpecificSuccess())
                for (std::size_t j = 0; j < tasks_.size(); ++j)
                    if (failureDuration_[j] != tasks_[j].duration)
                        return false;
            return true;
        }

        int AllocationProblem::robotIndex(int id) const
        {
            for (std::size_t i = 0; i < robots_.size(); ++i)
                if (robots_[i].id == id)
                    return static_cast<int>(i);
            return -1;
        }

        int AllocationProblem::taskIndex(int id) const
        {
            for (std::size_t j = 0; j < tasks_.size(); ++j)
                if (tasks_[j].id == id)
                    return static_cast<int>(j);
            return -1;
        }

        std::string AllocationProblem::robotName(std::size_t i) const
        {
            return robotNamed(i) ? robotNames_[i] : std::to_string(robots_[i].id);
        }

        std::string AllocationProblem::taskName(std::size_t j) const
        {
            return taskNamed(j) ? taskNames_[j] : std::to_string(tasks_[j].id);
        }

        void AllocationProblem::setRobotName(std::size_t i, std::string name)
        {
            if (i >= robots_.size() || name.empty())
                throw InputError("robots", "robot index out of range or empty name");
            robotNames_.resize(robots_.size());
            robotNames_[i] = std::move(name);
        }

        void AllocationProblem::setTaskName(std::size_t j, std::string name)
        {
            if (j >= tasks_.size() || name.empty())
                throw InputError("tasks", "task index out of range or empty name");
            taskNames_.resize(tasks_.size());
            taskNames_[j] = std::move(name);
        }

        void AllocationProblem::setUtility(std::size_t j, double utility)
        {
            if (j >= tasks_.size() || !(utility >= 0.0) || std::isinf(utility))
                throw InputError("tasks", "utility must be finite and >= 0");
            tasks_[j].utility = utility;
        }

        void AllocationProblem::setSuccess(std::size_t i, std::size_t j, double p)
        {
            if (i >= robots_.size() || j >= tasks_.size())
                throw InputError("success_overrides", "robot or task index out of range");
            if (!(p >= 0.0 && p <= 1.0))
                throw InputError("success_overrides", "success must be in [0, 1]");
            if (successOverride_.empty())
            {
                successOverride_.assign(robots_.size(), std::vector<double>(tasks_.size()));
                for (auto &row : successOverride_)
                    for (std::size_t k = 0; k < tasks_.size(); ++k)
                        row[k] = tasks_[k].success;
            }
            successOverride_[i][j] = p;
        }

        void AllocationProblem::setFailureDuration(std::size_t j, double seconds)
        {
            if (j >= tasks_.size())
                throw InputError("failure_duration", "task index out of range");
            if (!(seconds >= 0.0) || seconds > tasks_[j].duration)
                throw InputError("tasks[" + std::to_string(j) + "].failure_duration", "must be in [0, duration]");
            failureDuration_[j] = seconds;
        }
    }  // namespace allocation
}  // namespace fleet
