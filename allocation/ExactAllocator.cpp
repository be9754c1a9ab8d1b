#include "allocation/ExactAllocator.h"

#include <chrono>
#include <limits>

#include "allocation/AllocatorRegistry.h"
#include "allocation/RouteEvaluation.h"
#include "core/Error.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            constexpr double kInf = std::numeric_limits<double>::infinity();

            /** E[S * m + j]: earliest finish serving exactly S and ending at j; pred: the task before j (-1 first). */
            struct RouteTable
            {
                std::vector<double> finish;
                std::vector<int> pred;
            };

            /** Thrown by the subset loops when the time limit has passed. */
            struct TimeLimitReached
            {
            };

            /** Polls a steady-clock deadline every 4096 calls. */
            class Deadline
            {
            public:
                explicit Deadline(std::chrono::steady_clock::time_point at) : at_(at)
                {
                }
                void poll()
                {
                    if ((calls_++ & 4095u) == 0 && std::chrono::steady_clock::now() > at_)
                        throw TimeLimitReached();
                }

            private:
                std::chrono::steady_clock::time_point at_;
                std::size_t calls_{0};
            };

            RouteTable earliestFinish(const AllocationProblem &p, std::size_t robot, Deadline *deadline = nullptr)
            {
                const std::size_t m = p.taskCount();
                const std::size_t sets = std::size_t{1} << m;
                RouteTable table{std::vector<double>(sets * m, kInf), std::vector<int>(sets * m, -1)};
                auto serve = [&](double arrival, std::size_t j)
                {
                    const Task &t = p.task(j);
                    const double finish = std::max(t.release, arrival) + t.duration;
                    return finish <= t.deadline ? finish : kInf;
                };
                const double t0 = p.robotStartTime(robot);
                for (std::size_t j = 0; j < m; ++j)
                    table.finish[(std::size_t{1} << j) * m + j] = serve(t0 + p.robotToTask(robot, j), j);
                for (std::size_t s = 1; s < sets; ++s)
                    for (std::size_t i = 0; i < m; ++i)
                    {
                        if (deadline)
                            deadline->poll();
                        const double fi = table.finish[s * m + i];
                        if (!(fi < kInf))
                            continue;
                        for (std::size_t j = 0; j < m; ++j)
                        {
                            if (s & (std::size_t{1} << j))
                                continue;
                            const double fj = serve(fi + p.taskToTask(i, j), j);
                            const std::size_t idx = (s | (std::size_t{1} << j)) * m + j;
                            if (fj < table.finish[idx])
                            {
                                table.finish[idx] = fj;
                                table.pred[idx] = static_cast<int>(i);
                            }
                        }
                    }
                return table;
            }
        }  // namespace

        static std::vector<double> subsetValues(const AllocationProblem &problem, std::size_t robot, Deadline *deadline)
        {
            const std::size_t m = problem.taskCount();
            const RouteTable table = earliestFinish(problem, robot, deadline);
            std::vector<double> value(std::size_t{1} << m, 0.0);
            for (std::size_t s = 1; s < value.size(); ++s)
            {
                bool servable = false;
                for (std::size_t j = 0; j < m && !servable; ++j)
                    servable = table.finish[s * m + j] < kInf;
                if (!servable)
                    continue;
                for (std::size_t j = 0; j < m; ++j)
                    if (s & (std::size_t{1} << j))
                        value[s] += problem.success(robot, j) * problem.task(j).utility;
            }
            return value;
        }

        /** The subset DP of the class comment, polling \e deadline. */
        static AllocationResult solveDp(const AllocationProblem &problem, Deadline &deadline,
                                        std::chrono::steady_clock::time_point clockStart)
        {
            const std::size_t n = problem.robotCount();
            const std::size_t m = problem.taskCount();
            const std::size_t sets = std::size_t{1} << m;
            // best[i][S]: best servable subset of S for robot i (value and witness), by closure over subsets.
            std::vector<std::vector<double>> best(n);
            std::vector<std::vector<unsigned>> witness(n, std::vector<unsigned>(sets));
            for (std::size_t i = 0; i < n; ++i)
            {
                best[i] = subsetValues(problem, i, &deadline);
                for (std::size_t s = 0; s < sets; ++s)
                    witness[i][s] = best[i][s] > 0.0 ? static_cast<unsigned>(s) : 0u;
                for (std::size_t b = 0; b < m; ++b)
                    for (std::size_t s = 0; s < sets; ++s)
                        if ((s >> b & 1u) && best[i][s ^ (std::size_t{1} << b)] > best[i][s])
                        {
                            best[i][s] = best[i][s ^ (std::size_t{1} << b)];
                            witness[i][s] = witness[i][s ^ (std::size_t{1} << b)];
                        }
            }
            // g[i][S]: best utility of robots 0..i on tasks S; choice[i][S]: the part T given to robot i.
            std::vector<std::vector<double>> g(n, std::vector<double>(sets, 0.0));
            std::vector<std::vector<unsigned>> choice(n, std::vector<unsigned>(sets, 0u));
            std::size_t evaluated = 0;
            for (std::size_t s = 0; s < sets && n > 0; ++s)
            {
                g[0][s] = best[0][s];
                choice[0][s] = static_cast<unsigned>(s);
            }
            for (std::size_t i = 1; i < n; ++i)
                for (std::size_t s = 0; s < sets; ++s)
                {
                    double bestValue = -1.0;
                    for (std::size_t t = s;; t = (t - 1) & s)  // every T within S, including the empty set
                    {
                        deadline.poll();
                        ++evaluated;
                        const double v = g[i - 1][s ^ t] + best[i][t];
                        if (v > bestValue)
                        {
                            bestValue = v;
                            choice[i][s] = static_cast<unsigned>(t);
                        }
                        if (t == 0)
                            break;
                    }
                    g[i][s] = bestValue;
                }
            std::vector<std::vector<int>> routes(n);
            std::size_t s = sets - 1;
            for (std::size_t i = n; i-- > 0;)
            {
                const unsigned t = choice[i][s];
                routes[i] = ExactAllocator::routeFor(problem, i, witness[i][t]);
                s ^= t;
            }
            AllocationResult result = routeResult("exact", problem, routes);
            result.nodesExpanded = evaluated;
            result.certified = problem.deterministicLimit();
            if (!result.certified)
                result.note = "exact for nominal travel times only; expected utility evaluated under the model";
            result.runtimeSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
            return result;
        }
        ExactAllocator::ExactAllocator()
        {
            // largest instance (tasks) the oracle accepts
            declareParam<int>(
                "max_tasks", [this](int v) { maxTasks_ = v; }, [this] { return static_cast<int>(maxTasks_); },
                "1:1:20");
            // seconds; polled inside the subset loops (reached: the empty allocation, flagged)
            declareParam<double>(
                "time_limit", [this](double v) { timeLimit_ = v; }, [this] { return timeLimit_; }, "1e-6:1.:1e6");
        }

        std::vector<double> ExactAllocator::robotSubsetValues(const AllocationProblem &problem, std::size_t robot)
        {
            return subsetValues(problem, robot, nullptr);
        }

        std::vector<int> ExactAllocator::routeFor(const AllocationProblem &problem, std::size_t robot, unsigned subset)
        {
            const std::size_t m = problem.taskCount();
            if (subset == 0)
                return {};
            const RouteTable table = earliestFinish(problem, robot);
            int last = -1;
            for (std::size_t j = 0; j < m; ++j)
                if (table.finish[subset * m + j] < kInf &&
                    (last < 0 ||
                     table.finish[subset * m + j] < table.finish[subset * m + static_cast<std::size_t>(last)]))
                    last = static_cast<int>(j);
            std::vector<int> route;
            for (std::size_t s = subset; last >= 0;)
            {
                route.insert(route.begin(), last);
                const int before = table.pred[s * m + static_cast<std::size_t>(last)];
                s &= ~(std::size_t{1} << static_cast<std::size_t>(last));
                last = before;
            }
            return route;
        }

        AllocationResult ExactAllocator::allocate(const AllocationProblem &problem)
        {
            const auto clockStart = std::chrono::steady_clock::now();
            const std::size_t n = problem.robotCount();
            const std::size_t m = problem.taskCount();
            if (m > static_cast<std::size_t>(maxTasks_))
                throw InputError("--solver exact", std::to_string(m) + " tasks exceed max_tasks = " +
                                                       std::to_string(static_cast<int>(maxTasks_)));
            const double limit = callLimit(timeLimit_);
            Deadline deadline(clockStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(limit)));
            try
            {
                return solveDp(problem, deadline, clockStart);
            }
            catch (const TimeLimitReached &)
            {
                AllocationResult result = routeResult(name(), problem, std::vector<std::vector<int>>(n));
                result.budgetExhausted = true;
                result.clockStopped = true;
                result.note = (limit < timeLimit_ ? "call budget (" : "time_limit (") + std::to_string(limit) +
                              " s) reached before the subset DP finished: empty allocation, not optimal";
                result.runtimeSeconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
                return result;
            }
        }

    }  // namespace allocation
}  // namespace fleet

FLEET_REGISTER_ALLOCATOR(exact, (fleet::allocation::AllocatorInfo{
                                    "exact", "subset-DP oracle of the deterministic model (small epochs, certified)",
                                    14, true, [] { return std::make_unique<fleet::allocation::ExactAllocator>(); }}));
