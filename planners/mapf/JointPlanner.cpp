/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/JointPlanner.h"

#include <algorithm>

#include <ompl/base/PlannerData.h>

#include "planners/spaces/GridGoals.h"
#include "planners/spaces/JointGridStateSpace.h"

namespace fleet
{
    namespace planners
    {
        JointPlanner::JointPlanner(const ob::SpaceInformationPtr &si, const std::string &name)
          : ob::Planner(si, name)
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            specs_.optimizingPaths = false;
            addPlannerProgressProperty("high level expanded INTEGER",
                                       [this] { return std::to_string(highLevelExpanded_.load()); });
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(lowLevelExpanded_.load()); });
        }

        void JointPlanner::clear()
        {
            ob::Planner::clear();
            highLevelExpanded_ = 0;
            lowLevelExpanded_ = 0;
            sumOfCosts_ = -1;
            makespan_ = -1;
        }

        void JointPlanner::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            data.properties["high level expanded INTEGER"] = std::to_string(highLevelExpanded_.load());
            data.properties["low level expanded INTEGER"] = std::to_string(lowLevelExpanded_.load());
            if (sumOfCosts_ >= 0)
            {
                data.properties["sum of costs INTEGER"] = std::to_string(sumOfCosts_.load());
                data.properties["makespan INTEGER"] = std::to_string(makespan_.load());
            }
        }

        ob::PlannerStatus JointPlanner::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto *space = dynamic_cast<const JointGridStateSpace *>(si_->getStateSpace().get());
            if (space == nullptr)
                throw ompl::Exception(getName(), "needs a JointGridStateSpace");
            const ob::State *startState = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
            const auto goals = goalCells(*pdef_);
            if (!goals || startState == nullptr || goals->size() != space->agentCount())
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            const std::vector<Cell> starts = space->cells(startState);
            const InstanceVerdict verdict = checkInstance(space->grid(), starts, *goals);
            if (verdict.kind != InstanceVerdict::Plausible)
            {
                OMPL_INFORM("%s: %s", getName().c_str(), verdict.reason.c_str());
                if (verdict.kind == InstanceVerdict::InvalidStart)
                    return ob::PlannerStatus::INVALID_START;
                if (verdict.kind == InstanceVerdict::InvalidGoal)
                    return ob::PlannerStatus::INVALID_GOAL;
                return ob::PlannerStatus::ABORT;
            }
            const MapfInstance instance = makeInstance(space->grid(), starts, *goals);
            const JointSearchResult r = solveInstance(instance, [&ptc] { return ptc.eval(); });
            if (r.outcome == JointSearchResult::Stopped)
                return ob::PlannerStatus::TIMEOUT;
            if (r.outcome == JointSearchResult::Exhausted)
                return ob::PlannerStatus::ABORT;

            std::size_t horizon = 1;
            long soc = 0;
            for (const auto &p : r.paths)
            {
                horizon = std::max(horizon, p.size());
                soc += static_cast<long>(p.size()) - 1;
            }
            if (static_cast<int>(horizon) - 1 > space->horizon())
            {
                OMPL_ERROR("%s: plan longer than the space's horizon %d", getName().c_str(), space->horizon());
                return ob::PlannerStatus::ABORT;
            }
            auto path = std::make_shared<og::PathGeometric>(si_);
            ob::State *state = si_->allocState();
            const GridGraph &graph = *instance.graph;
            for (std::size_t t = 0; t < horizon; ++t)
            {
                for (std::size_t i = 0; i < r.paths.size(); ++i)
                {
                    const CellPath &p = r.paths[i];
                    state->as<JointGridStateSpace::StateType>()->setCell(i, graph.cell(p[std::min(t, p.size() - 1)]));
                }
                space->setTime(state, static_cast<int>(t));
                path->append(state);
            }
            si_->freeState(state);
            sumOfCosts_ = soc;
            makespan_ = static_cast<long>(horizon) - 1;
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet
