#ifndef FLEET_ALLOCATION_ROUTEEVALUATION_
#define FLEET_ALLOCATION_ROUTEEVALUATION_

#include <vector>

#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief Expected utility of robot \e robot executing the fixed task order \e route (task indices) under
            the problem's model: it travels to each task in turn, starts at max(r_j, arrival), earns p_ij u_j if it
            finishes by d_j (freed at s + Delta_j on success, s + Delta^f_j on failure), and fails on a late arrival
            (freed on arrival). Exact: it enumerates every outcome (with memoization on (position, time)). */
        double expectedRouteUtility(const AllocationProblem &problem, std::size_t robot, const std::vector<int> &route);

        /** \brief The nominal schedule of a fixed order: nominal travel times, every attempt succeeding. */
        std::vector<PlannedTask> nominalSchedule(const AllocationProblem &problem, std::size_t robot,
                                                 const std::vector<int> &route);

        /** \brief Builds the result of a route-based allocator: schedules, per-robot and total expected utility. */
        AllocationResult routeResult(const std::string &solver, const AllocationProblem &problem,
                                     const std::vector<std::vector<int>> &routes);
    }  // namespace allocation
}  // namespace fleet

#endif
