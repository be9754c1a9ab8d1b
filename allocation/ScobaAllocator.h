#ifndef FLEET_ALLOCATION_SCOBAALLOCATOR_
#define FLEET_ALLOCATION_SCOBAALLOCATOR_

#include <cstddef>

#include "allocation/Allocator.h"

namespace fleet
{
    namespace allocation
    {
        namespace scoba
        {
            class PolicySearch;
        }
        struct LagrangianResult;
        struct LagrangianOptions;

        /** \brief SCoBA (Choudhury et al., RSS 2020), as specified in docs/scoba.md §3-§4 for the warehouse
            model of paper §III-A: per robot an exact expectimax policy tree (scoba::PolicySearch), and across robots
            a best-first conflict-based search over tasks that lie on the reachable branches of more than one
            robot's policy. A conflict on task j among robots K branches into |K| children, child k keeping j and
            the others losing it (only it) and replanning; the node value is the sum of the per-robot values; the
            first conflict-free node popped is optimal for the partition objective
            J = max over disjoint S_1..S_n of sum_i V_i*(S_i). Ties: equal values pop in creation order; children
            are created in ascending robot id; the conflict chosen is the smallest task id.

            An incumbent (the best conflict-free node known: a priority-greedy start that fixes robots in order of
            their optimal values, CBBA's allocation with each robot limited to its CBBA tasks, repairs of popped
            nodes, conflict-free children) certifies optimality as soon as no open node can beat it. If the node or
            low-level state budget (both deterministic) or the optional time budget runs out, the incumbent is
            returned (after a last deterministic repair of the popped node: the smallest-id conflicting task goes to
            the robot that loses most without it) and the result says so: certified = false, budgetExhausted =
            true, gapBound = best open value - returned value. The result never contains a task on two robots'
            policies.

            Large epochs: if the exact root policies need more than root_state_budget low-level states, each robot
            is limited to the tasks of its CBBA route and those insertable into it with its nominal schedule on time
            (the restricted search, certified only by the Lagrangian bound). An uncertified result worth less than
            CBBA's plan is replaced by that plan, flagged.

            Lagrangian bound (lagrangian_bound, allocation/LagrangianBound.h), computed towards CBBA's value: an
            incumbent, or after a budget ran out the answer, that meets it is certified; a conflict-search node
            whose priced bound (sum_j lambda_j plus each robot's priced optimum over its allowed set) cannot beat
            the incumbent is closed; every answer's gap is bounded by it.

            Online use: call it at every replanning event with the robots' free cells and times and only the open
            (uncommitted) tasks; committed tasks are held fixed simply by leaving them out of the problem. Each
            free robot executes the first step of its policy (the first entry of its nominal plan). */
        class ScobaAllocator : public Allocator
        {
        public:
            ScobaAllocator();
            std::string name() const override
            {
                return "scoba";
            }
            AllocationResult allocate(const AllocationProblem &problem) override;

            void setNodeBudget(double n)
            {
                nodeBudget_ = static_cast<std::size_t>(n);
            }
            void setStateBudget(double n)
            {
                stateBudget_ = static_cast<std::size_t>(n);
            }
            void setTimeBudget(double seconds)
            {
                timeBudget_ = seconds;
            }
            void setPolicyTrees(bool on)
            {
                policyTrees_ = on;
            }
            void setStrongBranching(bool on)
            {
                strongBranching_ = on;
            }
            void setTreeNodeCap(double n)
            {
                treeNodeCap_ = static_cast<std::size_t>(n);
            }

        protected:
            /** \brief The smaller of the call budget and `time_budget` bounds a call. */
            bool stopsEarly() const override
            {
                return true;
            }

        private:
            AllocationResult solveEpoch(const AllocationProblem &problem, const AllocationResult &cbba,
                                        scoba::PolicySearch &search, const LagrangianResult &bound,
                                        const LagrangianOptions &lagrangian);

            std::size_t nodeBudget_{2000};
            std::size_t stateCap_{60000};
            std::size_t stateBudget_{40000};
            std::size_t rootStateBudget_{20000};
            std::size_t restrictedStateBudget_{20000};
            double timeBudget_{0.0};  ///< seconds, 0 = none (the `time_budget` parameter)
            double budget_{0.0};      ///< the bound of the call under way: the smaller positive of the two
            bool policyTrees_{false};
            bool strongBranching_{true};
            bool lagrangian_{true};
            std::size_t treeNodeCap_{10000};
        };
    }  // namespace allocation
}  // namespace fleet

#endif
