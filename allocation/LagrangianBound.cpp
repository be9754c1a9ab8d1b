#include "allocation/LagrangianBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "allocation/TaskSet.h"
#include "allocation/scoba/PolicySearch.h"

namespace fleet
{
    namespace allocation
    {
        LagrangianResult lagrangianBound(const AllocationProblem &problem, double lowerBound,
                                         const LagrangianOptions &options)
        {
            const std::size_t n = problem.robotCount(), m = problem.taskCount();
            LagrangianResult out;
            out.prices.assign(m, 0.0);
            std::vector<double> prices(m, 0.0), share(m), fractions;
            std::vector<char> exact(n, 1);
            {
                // Start at u_j (1 - 1/k_j) for a task k_j robots can reach: the price at which k_j robots that
                // each serve it with certainty stop gaining from it together (0 for a task only one can reach).
                scoba::PolicySearch reach(problem);
                std::vector<int> reachers(m, 0);
                for (std::size_t i = 0; i < n; ++i)
                {
                    const TaskSet feasible = reach.feasibleFromStart(i);
                    exact[i] = feasible.count() <= options.exactTasks;
                    feasible.forEach([&](std::size_t j) { ++reachers[j]; });
                }
                for (std::size_t j = 0; j < m; ++j)
                    if (reachers[j] > 1)
                        prices[j] = problem.task(j).utility * (1.0 - 1.0 / reachers[j]);
            }
            TaskSet all(m);
            for (std::size_t j = 0; j < m; ++j)
                all.set(j);
            out.bound = std::numeric_limits<double>::infinity();
            double alpha = 1.0;
            int stale = 0;
            AllocationProblem priced = problem;  // every utility is reset from the prices at each step
            for (int step = 0; step < options.iterations; ++step)
            {
                if (step > 0 && std::chrono::steady_clock::now() > options.deadline)
                    break;
                double value = 0.0;
                for (std::size_t j = 0; j < m; ++j)
                {
                    priced.setUtility(j, std::max(0.0, problem.task(j).utility - prices[j]));
                    value += prices[j];
                }
                std::fill(share.begin(), share.end(), 0.0);
                scoba::PolicySearch search(priced);
                out.exactRobots = 0;
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (exact[i])
                    {
                        search.setStateCap(search.statesSolved() + options.exactStates);
                        try
                        {
                            value += search.value(i, all);
                            // the subgradient direction: tasks on the policy's branches, at their success rate
                            search.used(i, all).forEach([&](std::size_t j) { share[j] += problem.success(i, j); });
                            ++out.exactRobots;
                            continue;
                        }
                        catch (const scoba::StateCapReached &)
                        {
                            exact[i] = 0;
                        }
                    }
                    value += search.rootBound(i, all, fractions);
                    for (std::size_t j = 0; j < m; ++j)
                        share[j] += fractions[j] * problem.success(i, j);
                }
                ++out.iterations;
                if (value < out.bound)
                {
                    out.bound = value;
                    out.prices = prices;
                    stale = 0;
                }
                else if (++stale >= 3)
                {
                    alpha /= 2.0;
                    stale = 0;
                }
                const double gap = value - lowerBound;
                if (gap <= 1e-9 * (1.0 + std::abs(lowerBound)))
                    break;  // it meets a known allocation: no smaller bound exists
                // dL/dlambda_j = 1 - sum_i P(i serves j), estimated by the shares; projected onto [0, u_j].
                double norm = 0.0;
                std::vector<double> direction(m);
                for (std::size_t j = 0; j < m; ++j)
                {
                    direction[j] = 1.0 - share[j];
                    if ((prices[j] <= 0.0 && direction[j] > 0.0) ||
                        (prices[j] >= problem.task(j).utility && direction[j] < 0.0))
                        direction[j] = 0.0;
                    norm += direction[j] * direction[j];
                }
                if (!(norm > 0.0))
                    break;
                const double length = alpha * gap / norm;
                for (std::size_t j = 0; j < m; ++j)
                    prices[j] = std::min(problem.task(j).utility, std::max(0.0, prices[j] - length * direction[j]));
            }
            if (out.iterations == 0)
                out.bound = std::numeric_limits<double>::infinity();
            return out;
        }

        void attachGapBound(const AllocationProblem &problem, AllocationResult &result,
                            const LagrangianOptions &options)
        {
            attachGapBound(result, lagrangianBound(problem, result.expectedUtility, options).bound);
        }

        void attachGapBound(AllocationResult &result, double upperBound)
        {
            result.upperBound = std::min(result.upperBound, upperBound);
            if (result.certified)
            {
                result.gapBound = 0.0;
                return;
            }
            const double lagrangian = std::max(0.0, result.upperBound - result.expectedUtility);
            result.gapBound = result.gapBound > 0.0 ? std::min(result.gapBound, lagrangian) : lagrangian;
        }
    }  // namespace allocation
}  // namespace fleet
