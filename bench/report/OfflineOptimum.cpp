#include "bench/report/OfflineOptimum.h"

#include "allocation/AllocationProblem.h"
#include "allocation/ExactAllocator.h"

namespace fleet
{
    std::optional<double> offlineOptimum(const World &world)
    {
        if (world.tasks.size() > kOfflineOptimumMaxTasks)
            return std::nullopt;
        std::vector<allocation::RobotStart> robots;
        for (std::size_t i = 0; i < world.starts.size(); ++i)
            robots.push_back(
                {static_cast<int>(i), nearestFreeCell(world.planning, {world.starts[i].x, world.starts[i].y}), 0.0});
        const auto problem = allocation::AllocationProblem::fromTravelTimes(robots, world.tasks, *world.travel);
        allocation::ExactAllocator exact;
        return exact.allocate(problem).expectedUtility;
    }
}  // namespace fleet
