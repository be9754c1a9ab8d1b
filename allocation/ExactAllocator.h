#ifndef FLEET_ALLOCATION_EXACTALLOCATOR_
#define FLEET_ALLOCATION_EXACTALLOCATOR_

#include <cstddef>
#include <vector>

#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief The oracle for the deterministic model (docs/scoba.md §8:
            the subset DP). Per robot, E[S, j] = earliest finish of a route serving exactly
            S and ending with j (earliest finish dominates: waiting is free, windows bound only from below and
            above); a set is servable if some E[S, j] is finite, and is worth sum of p_ij u_j. Robots are then
            combined over disjoint subsets, g_i(S) = max over T in S of g_{i-1}(S \ T) + best_i(T), in
            O(2^m m^2 n + 3^m n). Exact for the deterministic limit (certified), refused beyond max_tasks tasks.
            The loops poll time_limit; when it runs out the result is the empty allocation, flagged (budget
            exhausted, not certified).
            Under an uncertain model it optimises nominal times and reports the routes' expected utility under the
            model, uncertified. */
        class ExactAllocator : public Allocator
        {
        public:
            ExactAllocator();
            std::string name() const override
            {
                return "exact";
            }
            AllocationResult allocate(const AllocationProblem &problem) override;
            /** \brief Per-robot table: servable[S] and the value sum_{j in S} p_ij u_j (0 if not servable). */
            static std::vector<double> robotSubsetValues(const AllocationProblem &problem, std::size_t robot);
            /** \brief A route (task indices in order) serving exactly \e subset, or empty if none is feasible. */
            static std::vector<int> routeFor(const AllocationProblem &problem, std::size_t robot, unsigned subset);

        protected:
            /** \brief The smaller of the call budget and `time_limit` bounds a call. */
            bool stopsEarly() const override
            {
                return true;
            }

        private:
            double maxTasks_{14};
            double timeLimit_{60.0};  ///< seconds, polled in the subset loops
        };
    }  // namespace allocation
}  // namespace fleet

#endif
