#ifndef FLEET_ALLOCATION_LAGRANGIANBOUND_
#define FLEET_ALLOCATION_LAGRANGIANBOUND_

#include <chrono>
#include <cstddef>
#include <memory>
#include <vector>

#include "allocation/AllocationProblem.h"
#include "allocation/Allocator.h"
#include "allocation/TaskSet.h"

namespace fleet
{
    namespace allocation
    {
        namespace scoba
        {
            class PolicySearch;
        }

        /** \brief Settings of lagrangianBound(). */
        struct LagrangianOptions
        {
            int iterations{8};  ///< L(lambda) evaluations at most
            /** Low-level states per robot and step for its exact priced policy; a robot whose exact solve needs
                more uses the admissible capacity bound of scoba::PolicySearch from then on. */
            std::size_t exactStates{500};
            /** Only robots that can be on time for at most this many tasks try the exact solve. */
            std::size_t exactTasks{12};
            /** No step starts or goes on after it: the bound of the steps done, at least L(cap), is returned
                (infinite, with no prices, when it has passed already at the call). */
            std::chrono::steady_clock::time_point deadline{std::chrono::steady_clock::time_point::max()};
        };

        /** \brief The priced single-robot problems of one price vector lambda (lagrangianBound()): robot i earns
            p_ij u_j - lambda_j per on-time attempt of task j (clamped at 0), and L(lambda) = sum_j lambda_j + sum_i
            max_pi_i E_pi_i[its priced earnings] bounds the expected utility of every allocation. A sub-problem's
            bound is its exact optimum (scoba::PolicySearch over the tasks with a positive priced gain, when at
            most exactTasks and within exactStates states) or, beyond that, the admissible capacity bound of the
            search; restricted to an allowed set it bounds every allocation that gives robot i only tasks of it. */
        class PricedBound
        {
        public:
            PricedBound(const AllocationProblem &problem, std::vector<double> prices, const LagrangianOptions &options);
            ~PricedBound();
            /** \brief sum_j lambda_j. */
            double constant() const
            {
                return constant_;
            }
            /** \brief Upper bound on robot \e robot's priced optimum over \e allowed; \e attempts (if given) gets
                its policy's on-time attempt probability per task (the capacity bound's fractions when not exact),
                the subgradient. Sets \e exact to whether the value is the priced optimum. */
            double robot(std::size_t robot, const TaskSet &allowed, std::vector<double> *attempts = nullptr,
                         bool *exact = nullptr);

        private:
            const AllocationProblem &problem_;
            std::vector<double> prices_;
            LagrangianOptions options_;
            double constant_{0.0};
            /** One priced problem and search, or one per robot when p_ij depends on the robot. */
            std::vector<std::unique_ptr<AllocationProblem>> priced_;
            std::vector<std::unique_ptr<scoba::PolicySearch>> search_;
            std::vector<std::size_t> failedAt_;  ///< per robot: the task count at which its exact solve hit the cap
            bool waypoints_{false};  ///< a task attempted at a loss may raise a later task's on-time probability
            static constexpr double kWaypointUtility = 1e-9;  ///< relative utility of such a task
        };

        struct LagrangianResult
        {
            double bound{0.0};           ///< the smallest L(lambda) found: >= the expected utility of any allocation
            std::vector<double> prices;  ///< the lambda of that bound, by task index
            int iterations{0};           ///< L(lambda) evaluations
            std::size_t exactRobots{0};  ///< robots whose priced policy was solved exactly at the last step
            bool clockStopped{false};    ///< the deadline ended it before its iterations
        };

        /** \brief Upper bound on the expected utility of every allocation of \e problem, by Lagrangian relaxation of
            "a task is attempted by at most one robot" with task prices lambda_j in [0, cap_j], cap_j = max_i p_ij
            u_j over the robots that can be on time for j. With A_ij the probability that robot i attempts j on time
            (success then comes with probability p_ij, independently), E[U] = sum_ij p_ij u_j A_ij and sum_i A_ij
            <= 1, so for lambda >= 0

            E[U] <= sum_j lambda_j + sum_i max_pi_i E_pi_i[sum of (p_ij u_j - lambda_j) over its on-time attempts]
                  = L(lambda),

            each robot's single-robot policy problem against the prices (PricedBound). L(cap) = sum_j cap_j: every
            reachable task served once by its best robot. Every lambda gives a bound; from u-weighted start prices,
            projected subgradient steps (dL/dlambda_j = 1 - sum_i A_ij, the exact policies' attempt probabilities or
            the capacity bound's fractions; Polyak step towards \e lowerBound, the value of a known allocation,
            halved after three steps without progress) search for a small one and stop once it meets \e
            lowerBound. With lambda = 0 and tasks that no two robots can serve it is the optimum itself.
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
