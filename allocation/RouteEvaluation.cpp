#include "allocation/RouteEvaluation.h"

#include <unordered_map>
#include <utility>

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            /** Expected utility of route[k..] for a robot free after route[k-1] (or at its start, k = 0) at t. */
            class RouteValue
            {
            public:
                RouteValue(const AllocationProblem &p, std::size_t robot, const std::vector<int> &route)
                    : p_(p), robot_(robot), route_(route), memo_(route.size())
                {
                }
                double operator()(std::size_t k, double t)
                {
                    if (k == route_.size())
                        return 0.0;
                    const auto it = memo_[k].find(t);
                    if (it != memo_[k].end())
                        return it->second;
                    const std::size_t j = static_cast<std::size_t>(route_[k]);
                    const double tau =
                        k == 0 ? p_.robotToTask(robot_, j) : p_.taskToTask(static_cast<std::size_t>(route_[k - 1]), j);
                    const Task &task = p_.task(j);
                    const double ps = p_.success(robot_, j);
                    double value = 0.0;
                    for (const auto &o : p_.model().outcomes())
                    {
                        const double arrival = t + o.scale * tau;
                        const double start = std::max(task.release, arrival);
                        if (start + task.duration <= task.deadline)
                        {
                            double v = 0.0;
                            if (ps > 0.0)
                                v += ps * (task.utility + (*this)(k + 1, start + task.duration));
                            if (ps < 1.0)
                                v += (1.0 - ps) * (*this)(k + 1, start + p_.failureDuration(j));
                            value += o.probability * v;
                        }
                        else if (arrival < AllocationProblem::kUnreachable)
                            value += o.probability * (*this)(k + 1, arrival);
                    }
                    memo_[k].emplace(t, value);
                    return value;
                }

            private:
                const AllocationProblem &p_;
                std::size_t robot_;
                const std::vector<int> &route_;
                /** Per position, the values by start time: a route of 30 tasks under three travel outcomes has
                    some 10^5 of them (the first event of 1000 robots evaluates hundreds of such routes). */
                std::vector<std::unordered_map<double, double>> memo_;
            };
        }  // namespace

        double expectedRouteUtility(const AllocationProblem &problem, std::size_t robot, const std::vector<int> &route)
        {
            RouteValue value(problem, robot, route);
            return value(0, problem.robotStartTime(robot));
        }

        std::vector<PlannedTask> nominalSchedule(const AllocationProblem &problem, std::size_t robot,
                                                 const std::vector<int> &route)
        {
            const double scale = problem.model().outcomes()[problem.model().nominalIndex()].scale;
            std::vector<PlannedTask> plan;
            double t = problem.robotStartTime(robot);
            for (std::size_t k = 0; k < route.size(); ++k)
            {
                const std::size_t j = static_cast<std::size_t>(route[k]);
                const double tau = k == 0 ? problem.robotToTask(robot, j)
                                          : problem.taskToTask(static_cast<std::size_t>(route[k - 1]), j);
                const Task &task = problem.task(j);
                const double arrival = t + scale * tau;
                const double start = std::max(task.release, arrival);
                PlannedTask e;
                e.task = task.id;
                e.start = start;
                e.finish = start + task.duration;
                e.onTime = e.finish <= task.deadline;
                if (!e.onTime)
                    e.finish = e.start = arrival;  // a late attempt fails on arrival
                plan.push_back(e);
                t = e.finish;
            }
            return plan;
        }

        AllocationResult routeResult(const std::string &solver, const AllocationProblem &problem,
                                     const std::vector<std::vector<int>> &routes)
        {
            AllocationResult result;
            result.solver = solver;
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
            {
                RobotAssignment a;
                a.robot = problem.robot(i).id;
                a.plan = nominalSchedule(problem, i, routes[i]);
                a.expectedUtility = expectedRouteUtility(problem, i, routes[i]);
                result.expectedUtility += a.expectedUtility;
                result.assignments.push_back(std::move(a));
            }
            return result;
        }
    }  // namespace allocation
}  // namespace fleet
