/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LNS_COLLISIONREPAIR_
#define FLEET_PLANNERS_LNS_COLLISIONREPAIR_

#include <functional>
#include <random>

#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfInstance.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Settings of collisionRepair(). */
        struct CollisionRepairOptions
        {
            /** \brief Agents replanned together per repair. */
            std::size_t neighbourhood{8};
            /** \brief Cost limit of the first SIPP attempt per agent, as a multiple of its shortest path. */
            double w{2.0};
            /** \brief Repairs before giving up (Exhausted); 0: until the termination condition. */
            long maxRepairs{0};
        };

        /** \brief What collisionRepair() did. */
        struct CollisionRepairStats
        {
            long initialCollisions{0};  ///< collisions of the soft prioritized plan
            long repairs{0};            ///< neighbourhoods replanned
            long expanded{0};           ///< low-level states expanded
        };

        /** \brief The initial plan of MAPF-LNS2 (Li, Chen, Harabor, Stuckey, Koenig, "MAPF-LNS2: Fast Repairing for
            Multi-Agent Path Finding via Large Neighborhood Search", AAAI 2022), with the SIPP of prioritized planning
            as its low level in place of the paper's SIPPS: prioritized planning in a random order that never fails
            (an agent takes its SIPP path around the agents before it, first within w times its shortest path, then
            with no limit; when there is none, a shortest path with the fewest collisions with them, by space-time
            A*), then collision-repair LNS: a neighbourhood of a colliding agent and the agents it collides with
            (filled up with other colliding agents) is replanned the same way against all the others in a random
            order, and kept when it has fewer collisions (ties: lower sum of costs), until no collision is left. A
            collision is a vertex conflict, a swap, or an agent on another's goal after that one arrived, each
            counted per step. Returns Solved with collision-free paths, Stopped, or Exhausted after
            options.maxRepairs repairs (it does not prove an instance unsolvable). */
        JointSearchResult collisionRepair(const MapfInstance &instance, const CollisionRepairOptions &options,
                                          std::mt19937_64 &rng, const std::function<bool()> &stop,
                                          CollisionRepairStats &stats);
    }  // namespace planners
}  // namespace fleet

#endif
