/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/GridAStar.h"

#include <ompl/base/PlannerData.h>

#include "planners/registry/PlannerRegistry.h"
#include "planners/search/GridSearch.h"
#include "planners/spaces/GridGoals.h"
#include "planners/spaces/GridStateSpace.h"

namespace fleet
{
    namespace planners
    {
        GridAStar::GridAStar(const ob::SpaceInformationPtr &si) : ob::Planner(si, "GridAStar")
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            specs_.optimizingPaths = true;
            declareParam<double>("w", this, &GridAStar::setWeight, &GridAStar::getWeight, "1.:0.1:5.");
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(expanded_.load()); });
            addPlannerProgressProperty("high level expanded INTEGER", [] { return std::string("0"); });
        }

        void GridAStar::setWeight(double w)
        {
            if (!(w >= 1.0))
                throw ompl::Exception(getName(), "w must be >= 1");
            weight_ = w;
        }

        void GridAStar::clear()
        {
            ob::Planner::clear();
            expanded_ = 0;
        }

        void GridAStar::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            data.properties["low level expanded INTEGER"] = std::to_string(expanded_.load());
        }

        ob::PlannerStatus GridAStar::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto *space = dynamic_cast<const GridStateSpace *>(si_->getStateSpace().get());
            if (space == nullptr)
                throw ompl::Exception(getName(), "needs a GridStateSpace");
            const ob::State *start = pis_.nextStart();
            if (start == nullptr)
                return ob::PlannerStatus::INVALID_START;
            const auto goal = goalCells(*pdef_);
            if (!goal || goal->size() != 1)
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            if (ptc.eval())
                return ob::PlannerStatus::TIMEOUT;
            const Cell from = start->as<GridStateSpace::StateType>()->cell();
            const GridSearchResult r = gridAStarSearch(
                space->grid(), from, goal->front(), [&ptc] { return ptc.eval(); }, weight_);
            expanded_ = r.expanded;
            switch (r.status)
            {
                case GridSearchStatus::InvalidStart:
                    return ob::PlannerStatus::INVALID_START;
                case GridSearchStatus::InvalidGoal:
                    return ob::PlannerStatus::INVALID_GOAL;
                case GridSearchStatus::Unreachable:
                    OMPL_INFORM("%s: the goal cannot be reached from the start", getName().c_str());
                    return ob::PlannerStatus::ABORT;
                case GridSearchStatus::Stopped:
                    return ob::PlannerStatus::TIMEOUT;
                case GridSearchStatus::Found:
                    break;
            }
            auto path = std::make_shared<og::PathGeometric>(si_);
            ob::State *state = si_->allocState();
            for (const Cell &c : r.path)
            {
                state->as<GridStateSpace::StateType>()->setCell(c);
                path->append(state);
            }
            si_->freeState(state);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(GridAStar, (fleet::planners::PlannerInfo{
                                      "GridAStar", "optimal single-agent path (no time, no other agents); complete",
                                      fleet::planners::PlannerSpace::Grid, true,
                                      [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                      { return std::make_shared<fleet::planners::GridAStar>(si); }}));
