/* fleet example plugin: a planner compiled outside fleet that registers itself when the library is loaded. */

// Prioritized planning with the priorities reversed (the last agent of the instance first), built from fleet's
// installed space-time search and reservation table; it registers as "ReversePrioritized".
#include <ompl/base/PlannerData.h>

#include "core/TravelTimes.h"
#include "planners/prioritized/JointSolution.h"
#include "planners/prioritized/SpaceTimeReservations.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/spaces/GridGoals.h"

namespace example
{
    namespace ob = ompl::base;
    using namespace fleet;
    using namespace fleet::planners;

    class ReversePrioritized : public ob::Planner
    {
    public:
        explicit ReversePrioritized(const ob::SpaceInformationPtr &si) : ob::Planner(si, "ReversePrioritized")
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            addPlannerProgressProperty("low level expanded INTEGER", [this] { return std::to_string(expanded_); });
            addPlannerProgressProperty("high level expanded INTEGER", [] { return std::string("0"); });
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            checkValidity();
            const JointGridStateSpace &space = jointSpaceOf(si_, getName());
            const ob::State *start = pis_.nextStart();
            const auto goals = goalCells(*pdef_);
            if (start == nullptr || !goals)
                return ob::PlannerStatus::INVALID_START;
            const std::vector<Cell> starts = space.cells(start);
            SpaceTimeReservations reservations(space.grid());
            std::vector<std::vector<Cell>> paths(starts.size());
            for (std::size_t n = starts.size(); n-- > 0;)
            {
                const DistanceField field(space.grid(), (*goals)[n]);
                std::vector<int> toGoal(static_cast<std::size_t>(space.grid().cellCount()));
                for (int c = 0; c < space.grid().cellCount(); ++c)
                    toGoal[static_cast<std::size_t>(c)] = field.steps(space.grid().cellAt(c));
                const auto r = spaceTimeSearch(space.grid(), reservations, starts[n], (*goals)[n], toGoal,
                                               [&ptc] { return ptc.eval(); });
                expanded_ += static_cast<long>(r.expanded);
                if (r.stopped)
                    return ob::PlannerStatus::TIMEOUT;
                if (!r.path)
                    return ob::PlannerStatus::ABORT;
                paths[n] = *r.path;
                reservations.reserve(paths[n]);
            }
            addJointSolution(si_, pdef_, paths, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }

        void getPlannerData(ob::PlannerData &data) const override
        {
            ob::Planner::getPlannerData(data);
            data.properties["low level expanded INTEGER"] = std::to_string(expanded_);
        }

    private:
        long expanded_{0};
    };
}  // namespace example

FLEET_REGISTER_PLANNER(ReversePrioritized,
                       (fleet::planners::PlannerInfo{"ReversePrioritized",
                                                     "example plugin: prioritized planning, last agent first; "
                                                     "incomplete",
                                                     fleet::planners::PlannerSpace::Joint, false,
                                                     [](const ompl::base::SpaceInformationPtr &si)
                                                         -> ompl::base::PlannerPtr {
                                                         return std::make_shared<example::ReversePrioritized>(si);
                                                     }}));
