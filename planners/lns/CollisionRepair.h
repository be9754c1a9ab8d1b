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
            /** \brief Cost limit of SIPPS per agent, as a multiple of its shortest path (raised, when its goal is
                passed late, to the step from which the goal is free for good plus the shortest path). */
            double w{10.0};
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
            Multi-Agent Path Finding via Large Neighborhood Search", AAAI 2022) with its low level, SIPPS (sipps()):
            prioritized planning in a random order that never fails (each agent takes the path with the fewest
            collisions with the agents before it, then the lowest cost, among paths within options.w times its
            shortest one, or until its goal is free for good), then collision-repair LNS. A repair takes a random
            colliding agent and its part of the collision graph, breadth first; then, when at most
            options.neighbourhood agents collide, the agents near its collisions in space and time (on a cell within 6
            steps of a collision's cell, within that distance plus 4 steps of its time, nearest first: the last
            collisions are often at a goal another agent must pass, resolved only when a bystander makes room); then
            (in an order drawn each time) other colliding agents and agents whose paths cross its own (a collision
            neither of two agents can avoid alone often needs a third one to make way), up to options.neighbourhood
            agents; they are replanned the
            same way against all the others in a random order, and their new paths are kept unless they have more
            collisions (equal counts are kept, so that repairs move along plateaus), until no collision is left. A
            collision is a vertex conflict, a swap, or an agent on another's goal after that one arrived, each
            counted per step. Returns Solved with collision-free paths, Stopped, or Exhausted after
            options.maxRepairs repairs (it does not prove an instance unsolvable). */
        JointSearchResult collisionRepair(const MapfInstance &instance, const CollisionRepairOptions &options,
                                          std::mt19937_64 &rng, const std::function<bool()> &stop,
                                          CollisionRepairStats &stats);
    }  // namespace planners
}  // namespace fleet

#endif
