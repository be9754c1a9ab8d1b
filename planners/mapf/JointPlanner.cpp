/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/JointPlanner.h"

#include <algorithm>
#include <sstream>

#include <ompl/base/PlannerData.h>

#include "planners/mapf/JointSolution.h"
#include "planners/spaces/GridGoals.h"

namespace fleet
{
    namespace planners
    {
        JointPlanner::JointPlanner(const ob::SpaceInformationPtr &si, const std::string &name) : ob::Planner(si, name)
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            specs_.optimizingPaths = false;
            addPlannerProgressProperty("high level expanded INTEGER",
                                       [this] { return std::to_string(highLevelExpanded_.load()); });
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(lowLevelExpanded_.load()); });
        }

        void JointPlanner::addAnytimeProgressProperties(const std::atomic<long> &bestSumOfCosts,
                                                        const std::atomic<double> &firstSolutionSeconds,
                                                        const std::atomic<double> &bestSolutionSeconds)
        {
            auto text = [](double seconds)
            {
                std::ostringstream out;
                out.precision(17);
                out << seconds;
                return out.str();
            };
            addPlannerProgressProperty("best sum of costs INTEGER",
                                       [&bestSumOfCosts] { return std::to_string(bestSumOfCosts.load()); });
            addPlannerProgressProperty("first solution time REAL",
                                       [&firstSolutionSeconds, text] { return text(firstSolutionSeconds.load()); });
            addPlannerProgressProperty("best solution time REAL",
                                       [&bestSolutionSeconds, text] { return text(bestSolutionSeconds.load()); });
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
                data.properties["reported sum of costs INTEGER"] = std::to_string(sumOfCosts_.load());
                data.properties["makespan INTEGER"] = std::to_string(makespan_.load());
            }
        }

        ob::PlannerStatus JointPlanner::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            sumOfCosts_ = -1;
            makespan_ = -1;
            gaveUp_ = false;
            failureReason_.clear();
            const JointGridStateSpace &space = jointSpaceOf(si_, getName());
            const ob::State *startState = pdef_->getStartStateCount() > 0 ? pdef_->getStartState(0) : nullptr;
            const auto goals = goalCells(*pdef_);
            if (!goals || startState == nullptr || goals->size() != space.agentCount())
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            const std::vector<Cell> starts = space.cells(startState);
            const std::function<bool()> stop = [&ptc] { return ptc.eval(); };
            const InstanceVerdict verdict = checkInstance(space.grid(), starts, *goals, stop);
            if (verdict.kind == InstanceVerdict::Stopped)
                return ob::PlannerStatus::TIMEOUT;
            if (verdict.kind != InstanceVerdict::Plausible)
            {
                OMPL_INFORM("%s: %s", getName().c_str(), verdict.reason.c_str());
                failureReason_ = verdict.reason;
                if (verdict.kind == InstanceVerdict::InvalidStart)
                    return ob::PlannerStatus::INVALID_START;
                if (verdict.kind == InstanceVerdict::InvalidGoal)
                    return ob::PlannerStatus::INVALID_GOAL;
                return ob::PlannerStatus::ABORT;
            }
            const MapfInstance instance = makeInstance(space.grid(), starts, *goals, stop);
            if (instance.distanceToGoal.size() != instance.agentCount())
                return ob::PlannerStatus::TIMEOUT;  // stopped while building the distance tables
            const JointSearchResult r = solveInstance(instance, stop);
            if (r.outcome == JointSearchResult::Stopped)
                return ob::PlannerStatus::TIMEOUT;
            if (r.outcome == JointSearchResult::Exhausted)
            {
                gaveUp_ = r.gaveUp;
                failureReason_ = r.reason;
                return ob::PlannerStatus::ABORT;
            }

            if (r.paths.size() != instance.agentCount())
                throw ompl::Exception(getName(), "solveInstance returned " + std::to_string(r.paths.size()) +
                                                     " paths for " + std::to_string(instance.agentCount()) + " agents");
            std::size_t steps = 1, longest = 0;
            long soc = 0;
            std::vector<std::vector<Cell>> cells(r.paths.size());
            for (std::size_t i = 0; i < r.paths.size(); ++i)
            {
                if (r.paths[i].empty() || r.paths[i].front() != instance.starts[i])
                    throw ompl::Exception(getName(), "solveInstance returned a path for agent " + std::to_string(i) +
                                                         " that does not begin on its start");
                if (r.paths[i].size() > steps)
                {
                    steps = r.paths[i].size();
                    longest = i;
                }
                soc += static_cast<long>(r.paths[i].size()) - 1;
                for (const int c : r.paths[i])
                    cells[i].push_back(instance.graph->cell(c));
            }
            if (static_cast<int>(steps) - 1 > space.horizon())
            {
                failureReason_ = "agent " + std::to_string(longest) + "'s path of " + std::to_string(steps - 1) +
                                 " steps is longer than the space's horizon " + std::to_string(space.horizon());
                OMPL_ERROR("%s: %s", getName().c_str(), failureReason_.c_str());
                return ob::PlannerStatus::ABORT;
            }
            addJointSolution(si_, pdef_, cells, getName());
            sumOfCosts_ = soc;
            makespan_ = static_cast<long>(steps) - 1;
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet
