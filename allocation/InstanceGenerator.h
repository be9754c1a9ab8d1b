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

        /** \brief Parameters of the mixed-window family (docs/allocation.md "Benchmark"): an open side x side grid
            with Manhattan travel at \e speed, and windows of every kind at once. */
        struct MixedOptions
        {
            int robots{4};
            int tasks{10};
            std::uint64_t seed{1};
            int side{20};
            double speed{2.0};
        };

        /** \brief A random epoch of the mixed family, built to stress the allocators where the default family does
            not: each task's window is loose (slack 2..10 times the longest leg), medium (0.5..2 times), tight (at
            most a quarter of it), chained (released when the previous task can have been served and reached) or
            nested (inside the previous task's window), one kind in five each; a fifth of the tasks take no time;
            a quarter share the cell of an earlier task or robot; a quarter of the robots are ready only late in
            the horizon; success is 0, 1 or uniform in [0.5, 1) (steps of 1/64) with probabilities 1/6, 1/6, 2/3.
            Releases are uniform in [0, 60 tasks / robots] s. Travel is given as explicit matrices (metric). Every
            draw comes from one std::mt19937_64 seeded with options.seed (portable integer reduction). */
        AllocationProblem generateMixedInstance(const MixedOptions &options,
                                                TravelModel model = TravelModel::deterministic());
    }  // namespace allocation
}  // namespace fleet

#endif
