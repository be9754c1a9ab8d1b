#ifndef FLEET_ALLOCATION_INSTANCEGENERATOR_
#define FLEET_ALLOCATION_INSTANCEGENERATOR_

#include <cstdint>

#include "allocation/AllocationProblem.h"
#include "core/Grid.h"
#include "core/TravelTimes.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief Parameters of a generated planning epoch (docs/allocation.md "Benchmark"). Times in seconds,
            integers so that every time the solvers compare is exact. */
        struct GeneratorOptions
        {
            int robots{4};
            int tasks{10};
            std::uint64_t seed{1};
            /** Releases are uniform in [0, horizon]; 0 = 60 s per task per robot (tasks / robots * 60). */
            double horizon{0.0};
            int minDuration{2};
            int maxDuration{10};
            /** Deadline = release + duration + slack, slack uniform in [minSlack, maxSlack]. */
            int minSlack{10};
            int maxSlack{90};
        };

        /** \brief A random epoch on \e grid: robots and tasks on distinct random free cells of the largest
            reachable area, utilities in 1..5, success 1 for a third of the tasks and uniform in [0.5, 1) otherwise
            (in steps of 1/64), travel by BFS distances at the speed of \e travel. Every draw comes from one
            std::mt19937_64 seeded with options.seed, through a portable integer reduction, so the instance is the
            same on every platform. */
        AllocationProblem generateInstance(const OccupancyGrid &grid, const TravelTimes &travel,
                                           const GeneratorOptions &options,
                                           TravelModel model = TravelModel::deterministic());
    }  // namespace allocation
}  // namespace fleet

#endif
