#ifndef FLEET_ALLOCATION_CBBAALLOCATOR_
#define FLEET_ALLOCATION_CBBAALLOCATOR_

#include <chrono>
#include <cstddef>
#include <vector>

#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief The consensus-based bundle algorithm (Choi, Brunet, How, IEEE T-RO 2009) with time windows, run
            synchronously on a fully connected network. Phase 1: each robot greedily grows its bundle by the task
            of largest marginal score (best insertion position in its path that keeps every task of the path inside
            its window with nominal travel), bidding only where it outbids the current winner. Phase 2: per task
            the highest bid wins (ties: smaller robot id); a robot outbid on a task drops it and everything it
            added after it. Repeats until no bundle changes (or max_iterations).

            Path score: sum of p_ij u_j exp(-(f_j - now) / discount_time), the time-discounted reward of the CBBA
            paper, so that nearer robots outbid farther ones for the same task. Bids are capped by the previous bid
            of the bundle (non-increasing bids, which keeps the marginal gains diminishing and the iteration
            convergent). The final allocation is scored by the common objective (expected utility).

            Cost: an insertion query is O(log L) per position (prefix sums of the path's rewards and waits) and
            starts at the first position whose latest on-time arrival is not before the task's earliest finish (a
            binary search: latest arrivals do not decrease along the path); it stops at a position that earns the
            task's reward at r_j + Delta_j without delaying anything (no insertion does better, and it stays the best
            while the bundle grows after it); the path tables are re-tabulated only from the insertion point on. The
            bundle step scans tasks by an upper bound on their bid and stops at the first that cannot win; a robot
            whose bundle the consensus left alone and whose bid ceilings outbid nobody skips its bundle phase. None
            of these changes the result. */
        class CbbaAllocator : public Allocator
        {
        public:
            CbbaAllocator();
            std::string name() const override
            {
                return "cbba";
            }
            AllocationResult allocate(const AllocationProblem &problem) override;
            /** \brief No bundle adds a task after \e deadline: the round in progress is undone, back to the
                bundles of the last consensus, and one step of the sequential greedy auction then gives every
                robot one task more at most from those nobody holds (highest bids first), flagged clockStopped. The
                budget of a caller that uses CBBA as a warm start. */
            void setDeadline(std::chrono::steady_clock::time_point deadline)
            {
                deadline_ = deadline;
            }

        protected:
            /** \brief No bundle adds a task later than the call budget into a call, on top of setDeadline. */
            bool stopsEarly() const override
            {
                return true;
            }

        private:
            double discountTime_{0.0};  ///< 0: the horizon (latest deadline - now)
            double maxIterations_{1000};
            double maxBundle_{0.0};  ///< 0: no limit
            std::chrono::steady_clock::time_point deadline_{std::chrono::steady_clock::time_point::max()};
        };
    }  // namespace allocation
}  // namespace fleet

#endif
