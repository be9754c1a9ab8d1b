/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/cbs/CBS.h"

#include "planners/registry/PlannerRegistry.h"

namespace fleet
{
    namespace planners
    {
        CBS::CBS(const ob::SpaceInformationPtr &si) : JointPlanner(si, "CBS")
        {
            specs_.optimizingPaths = true;
            declareParam<bool>("prioritize_conflicts", this, &CBS::setPrioritizeConflicts, &CBS::getPrioritizeConflicts,
                               "0,1");
            declareParam<bool>("bypass", this, &CBS::setBypass, &CBS::getBypass, "0,1");
            declareParam<bool>("target_reasoning", this, &CBS::setTargetReasoning, &CBS::getTargetReasoning, "0,1");
            declareParam<bool>("corridor_reasoning", this, &CBS::setCorridorReasoning, &CBS::getCorridorReasoning,
                               "0,1");
            declareParam<bool>("rectangle_reasoning", this, &CBS::setRectangleReasoning, &CBS::getRectangleReasoning,
                               "0,1");
            declareParam<int>("heuristic", this, &CBS::setHeuristic, &CBS::getHeuristic, "0:1:3");
            declareParam<int>("window", this, &CBS::setWindow, &CBS::getWindow, "0:1:1000000");
        }

        void CBS::setHeuristic(int h)
        {
            if (h < 0 || h > 3)
                throw ompl::Exception(getName(), "heuristic must be 0 (none), 1 (CG), 2 (DG) or 3 (WDG)");
            options_.conflictGraphHeuristic = h >= 1;
            options_.dependencyGraph = h == 2;
            options_.weightedDependencyGraph = h == 3;
        }

        void CBS::setWindow(int w)
        {
            if (w < 0)
                throw ompl::Exception(getName(), "window must be >= 0 (0: no window)");
            options_.window = w > 0 ? w : -1;
        }

        JointSearchResult CBS::solveInstance(const MapfInstance &instance, const std::function<bool()> &stop)
        {
            CbsSearch search(instance, options_, highLevelExpanded_, lowLevelExpanded_);
            return search.run(stop);
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(CBS, (fleet::planners::PlannerInfo{
                                "CBS", "optimal sum of costs; complete on solvable instances",
                                fleet::planners::PlannerSpace::Joint, true,
                                [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                { return std::make_shared<fleet::planners::CBS>(si); }}));
