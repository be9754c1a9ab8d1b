#ifndef FLEET_ALLOCATION_NEARESTALLOCATOR_
#define FLEET_ALLOCATION_NEARESTALLOCATOR_

#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief The greedy baseline's rule: robots in id order, each claims the nearest unclaimed reachable task
            (nominal travel time, ties: smaller id) whose deadline has not passed when the robot is free, with no
            other feasibility reasoning; rounds repeat until every task is claimed. A task reached too late to
            finish in its window fails and the robot moves on from there on arrival. */
        class NearestAllocator : public Allocator
        {
        public:
            std::string name() const override
            {
                return "nearest";
            }
            AllocationResult allocate(const AllocationProblem &problem) override;
        };
    }  // namespace allocation
}  // namespace fleet

#endif
