/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_MAPF_PLANCHECK_
#define FLEET_PLANNERS_MAPF_PLANCHECK_

#include <string>
#include <vector>

#include "planners/mapf/MapfProblem.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Checks a plan against docs/mapf-model.md §3: one path per agent, from its start to its goal, free
           cells, 4-connected moves or waits, no vertex conflict (agents held on their goals after arrival) and no swap.
            Returns an empty string when the plan is valid, else what is wrong (first problem found). \e window >= 0
            (a windowed planner's plan): conflicts only at steps 0 .. window and on moves ending by then. */
        std::string checkPlan(const MapfProblem &problem, const std::vector<std::vector<Cell>> &paths, int window = -1);

        /** \brief Sum of (size - 1) and max of (size - 1) over \e paths (paths without trailing goal repeats). */
        long sumOfCosts(const std::vector<std::vector<Cell>> &paths);
        long makespan(const std::vector<std::vector<Cell>> &paths);
    }  // namespace planners
}  // namespace fleet

#endif
