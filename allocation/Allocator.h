#ifndef FLEET_ALLOCATION_ALLOCATOR_
#define FLEET_ALLOCATION_ALLOCATOR_

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/GenericParam.h>

#include "allocation/AllocationProblem.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief One entry (T_j, s_j, f_j) of a robot's schedule, eq. (14), for the nominal plan (nominal travel
            times, every attempt succeeding). \e onTime is false only for allocators that do no feasibility
            reasoning (nearest): such an entry is attempted late and fails. */
        struct PlannedTask
        {
            int task{0};  ///< task id
            double start{0.0};
            double finish{0.0};
            bool onTime{true};
        };

        struct RobotAssignment
        {
            int robot{0};  ///< robot id
            std::vector<PlannedTask> plan;
            double expectedUtility{0.0};  ///< this robot's expected utility under the problem's model
        };

        /** \brief One outcome of an attempt in a SCoBA policy tree: travel outcome k and success or failure (or a
            late arrival), with its probability given the attempt, and the decision node that follows (-1 = stop). */
        struct PolicyBranch
        {
            double probability{0.0};
            double arrival{0.0};
            double start{0.0};
            double freeAt{0.0};  ///< when the robot is free again
            bool onTime{true};
            bool success{false};
            int next{-1};
        };

        /** \brief A decision node of a per-robot policy: attempt \e task (id) departing at \e time, or stop
            (task = -1, no branches). \e value is the expected utility from here on. */
        struct PolicyNode
        {
            int task{-1};
            double time{0.0};
            double value{0.0};
            std::vector<PolicyBranch> branches;
        };

        /** \brief A robot's conditional plan (docs/scoba.md §1, §3.4): node 0 is the root. */
        struct PolicyTree
        {
            int robot{0};
            double value{0.0};
            std::vector<PolicyNode> nodes;
            bool truncated{false};  ///< the node cap was reached while writing it out
        };

        /** \brief What every allocator returns. */
        struct AllocationResult
        {
            std::string solver;
            std::vector<RobotAssignment> assignments;  ///< one per robot, ascending robot id
            double expectedUtility{0.0};               ///< under the problem's model, a task counted once
            std::size_t nodesExpanded{0};              ///< solver-specific search effort (see docs/allocation.md)
            std::size_t lowLevelStates{0};             ///< SCoBA: per-robot search states solved
            double runtimeSeconds{0.0};
            /** \brief True when the result is proven optimal for the solver's objective (SCoBA: the partition
                objective of docs/scoba.md §4 under the model; exact: the deterministic model). */
            bool certified{false};
            bool budgetExhausted{false};
            /** \brief A wall-clock limit (a time budget, a call budget, a caller's deadline) stopped part of the call:
                the answer may differ on a faster or slower machine. */
            bool clockStopped{false};
            /** \brief Upper bound on (optimum - expectedUtility): 0 when certified; else the smaller of the solver's
                own bound (SCoBA: best open node) and upperBound - expectedUtility (attachGapBound). */
            double gapBound{0.0};
            /** \brief Upper bound on the expected utility of every allocation (the Lagrangian bound of
                allocation/LagrangianBound.h), infinity when not computed. */
            double upperBound{std::numeric_limits<double>::infinity()};
            std::string note;
            std::vector<PolicyTree> policyTrees;  ///< SCoBA, when requested
        };

        /** \brief The common interface: build an AllocationProblem for the current epoch, call allocate().
            Tunables are declared in the constructor on params(), an OMPL ParamSet, with
            declareParam<double/int/bool>(name, setter, getter, "lo:step:hi") as OMPL planners do; they are set by
            name from text with applyParams() (planners/registry/ParamText.h), which checks type and range. A new
            allocator registers itself with FLEET_REGISTER_ALLOCATOR (allocation/AllocatorRegistry.h). */
        class Allocator
        {
        public:
            virtual ~Allocator() = default;
            virtual std::string name() const = 0;
            virtual AllocationResult allocate(const AllocationProblem &problem) = 0;
            /** \brief Bounds every later allocate() call to \e seconds of wall clock (0: no bound), on top of the
                allocator's own limits: a call that reaches it returns the best allocation it has by then, flagged
                (AllocationResult::budgetExhausted). Returns false when the allocator has no way to stop early (a
                single pass), so that the caller counts its overruns instead. */
            bool setCallBudget(double seconds)
            {
                callBudget_ = seconds;
                return seconds <= 0.0 || stopsEarly();
            }
            ompl::base::ParamSet &params()
            {
                return params_;
            }
            const ompl::base::ParamSet &params() const
            {
                return params_;
            }

        protected:
            /** \brief True when allocate() honours the call budget (callLimit()); false for a single pass. */
            virtual bool stopsEarly() const
            {
                return false;
            }
            /** \brief The bound of a call with the allocator's own limit \e own (seconds, 0: none): the smaller of it
               and the call budget, 0 when neither is set. */
            double callLimit(double own) const
            {
                return own > 0.0 && callBudget_ > 0.0 ? std::min(own, callBudget_) : std::max(own, callBudget_);
            }
            /** \brief Declares tunable \e name of type T (double, int or bool) with its range suggestion
                ("lo:step:hi", bounds inclusive; "0,1" for bool), as ompl::base::Planner::declareParam does. */
            template <typename T, typename Setter, typename Getter>
            void declareParam(const std::string &name, const Setter &setter, const Getter &getter,
                              const std::string &rangeSuggestion)
            {
                params_.declareParam<T>(name, setter, getter);
                params_[name].setRangeSuggestion(rangeSuggestion);
            }

            ompl::base::ParamSet params_;
            double callBudget_{0.0};  ///< setCallBudget's seconds, 0 = none
        };
    }  // namespace allocation
}  // namespace fleet

#endif
