#ifndef FLEET_CORE_WORLD_
#define FLEET_CORE_WORLD_

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/Scenario.h"
#include "core/TravelTimes.h"

namespace fleet
{
    /** \brief One episode's world, built from a scenario and an episode seed: the occupancy grid G, the planning
        grid G~ = inflate(G, r_rob), robot start poses and tasks (given, or drawn from the seed), and the travel
        times on G~. */
    struct World
    {
        Scenario scenario;
        std::uint64_t seed{0};
        OccupancyGrid grid;
        OccupancyGrid planning;
        std::optional<CellRect> spawnZone;
        std::vector<Pose> starts;
        std::vector<Task> tasks;
        std::unique_ptr<TravelTimes> travel;
        /** With a League of Robot Runners problem: how many tasks are revealed at any time (the next hidden one,
            in order, whenever one is resolved); 0: tasks are revealed by their release times. */
        int revealPool{0};

        int robotCount() const
        {
            return static_cast<int>(starts.size());
        }
    };

    /** \brief Builds the world. Throws InputError naming the scenario file and field when a given start or
        task lies in an obstacle of G~ or cannot be reached, or when the map has no room for what was asked. */
    World buildWorld(const Scenario &scenario, std::uint64_t seed);

    /** \brief The free cell of \e grid nearest to \e p (the cell containing it when free; otherwise the closest
        free cell centre, ties broken by row then column). Returns \e p's cell when the grid has no free cell. */
    Cell nearestFreeCell(const OccupancyGrid &grid, const Vec2 &p);

    /** \brief Labels the 4-connected components of the free cells (-1 for blocked cells); returns the count. */
    int labelComponents(const OccupancyGrid &grid, std::vector<int> &labels);
}  // namespace fleet

#endif
