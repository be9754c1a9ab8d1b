#ifndef FLEET_ALLOCATION_LAGRANGIANBOUND_
#define FLEET_ALLOCATION_LAGRANGIANBOUND_

#include <chrono>
#include <cstddef>
#include <vector>

#include "allocation/AllocationProblem.h"
#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief Settings of lagrangianBound(). */
        struct LagrangianOptions
        {
            int iterations{8};  ///< L(lambda) evaluations at most
            /** Low-level states per robot and step for its exact priced policy; a robot whose exact solve needs
                more uses the admissible capacity bound of scoba::PolicySearch from then on. */
            std::size_t exactStates{500};
            /** Only robots that can be on time for at most this many tasks try the exact solve. */
            std::size_t exactTasks{12};
            /** No step starts after it (the bound of the steps done is returned). */
            std::chrono::steady_clock::time_point deadline{std::chrono::steady_clock::time_point::max()};
        };

        struct LagrangianResult
        {
            double bound{0.0};           ///< the smallest L(lambda) found: >= the expected utility of any allocation
            std::vector<double> prices;  ///< the lambda of that bound, by task index
            int iterations{0};           ///< L(lambda) evaluations
            std::size_t exactRobots{0};  ///< robots whose priced policy was solved exactly at the last step
        };

        /** \brief Upper bound on the expected utility of every allocation of \e problem, by Lagrangian relaxation of
            "a task counts once" with task prices lambda_j in [0, u_j]:

            E[U] = sum_j u_j P(some robot serves j) <= sum_j u_j min(1, sum_i P(i serves j))
                 <= sum_j [lambda_j + (u_j - lambda_j) sum_i P(i serves j)],

            (min(1, a) <= theta + (1 - theta) a for theta in [0, 1]), so E[U] <= L(lambda) = sum_j lambda_j +
            sum_i max_pi_i E_pi_i[sum of (u_j - lambda_j) over the tasks robot i serves]: each robot's single-robot
            policy problem with utilities u_j - lambda_j, solved exactly (scoba::PolicySearch, for robots with at
            most options.exactTasks reachable tasks, within options.exactStates) or bounded from above by its admissible
           capacity bound. Every lambda gives a bound; subgradient steps (Polyak step towards \e lowerBound, the value
           of a known allocation, halved after three steps without progress) search for a small one and stop once it
           meets \e lowerBound. With lambda = 0 and tasks that no two robots can serve it is the optimum itself.
           Deterministic. */
        LagrangianResult lagrangianBound(const AllocationProblem &problem, double lowerBound,
                                         const LagrangianOptions &options = LagrangianOptions());

        /** \brief Sets result.upperBound to lagrangianBound(problem, result.expectedUtility) (unless it holds a
            smaller one already) and result.gapBound to 0 for a certified result, else to the smaller of the
            solver's own positive bound and upperBound - expectedUtility. */
        void attachGapBound(const AllocationProblem &problem, AllocationResult &result,
                            const LagrangianOptions &options = LagrangianOptions());
        /** \brief The same with a known upper bound on every allocation's expected utility. */
        void attachGapBound(AllocationResult &result, double upperBound);
    }  // namespace allocation
}  // namespace fleet

#endif
