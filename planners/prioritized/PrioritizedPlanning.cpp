/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/prioritized/PrioritizedPlanning.h"

#include <algorithm>
#include <numeric>
#include <set>

#include <ompl/base/PlannerData.h>

#include "core/TravelTimes.h"
#include "planners/prioritized/JointSolution.h"
#include "planners/prioritized/SpaceTimeReservations.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/spaces/GridGoals.h"

namespace fleet
{
    namespace planners
    {
        PrioritizedPlanning::PrioritizedPlanning(const ob::SpaceInformationPtr &si)
          : ob::Planner(si, "PrioritizedPlanning")
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            declareParam<int>("order", this, &PrioritizedPlanning::setOrder, &PrioritizedPlanning::getOrder, "0:1:2");
            addPlannerProgressProperty("high level expanded INTEGER", [this] { return std::to_string(planned_.load()); });
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(lowExpanded_.load()); });
        }

        void PrioritizedPlanning::setOrder(int order)
        {
            if (order < 0 || order > 2)
                throw ompl::Exception(getName(), "order must be 0, 1 or 2");
            order_ = order;
        }

        void PrioritizedPlanning::clear()
        {
            ob::Planner::clear();
            lowExpanded_ = 0;
            planned_ = 0;
            failedAgent_ = -1;
        }

        void PrioritizedPlanning::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            data.properties["high level expanded INTEGER"] = std::to_string(planned_.load());
            data.properties["low level expanded INTEGER"] = std::to_string(lowExpanded_.load());
        }

        ob::PlannerStatus PrioritizedPlanning::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const JointGridStateSpace &space = jointSpaceOf(si_, getName());
            const ob::State *start = pis_.nextStart();
            if (start == nullptr)
                return ob::PlannerStatus::INVALID_START;
            const auto goals = goalCells(*pdef_);
            const std::vector<Cell> starts = space.cells(start);
            if (!goals || goals->size() != starts.size())
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            const OccupancyGrid &grid = space.grid();
            const std::size_t k = starts.size();
            std::set<std::pair<int, int>> seen;
            std::vector<std::vector<int>> toGoal(k);
            for (std::size_t i = 0; i < k; ++i)
            {
                if (!seen.insert({(*goals)[i].x, (*goals)[i].y}).second || grid.blocked((*goals)[i]))
                {
                    OMPL_INFORM("%s: agent %zu's goal is blocked or shared", getName().c_str(), i);
                    return ob::PlannerStatus::INVALID_GOAL;
                }
                const DistanceField field(grid, (*goals)[i]);
                toGoal[i].resize(static_cast<std::size_t>(grid.cellCount()));
                for (int c = 0; c < grid.cellCount(); ++c)
                    toGoal[i][static_cast<std::size_t>(c)] = field.steps(grid.cellAt(c));
                if (!field.reachable(starts[i]))
                {
                    OMPL_INFORM("%s: agent %zu cannot reach its goal", getName().c_str(), i);
                    return ob::PlannerStatus::INVALID_GOAL;
                }
            }
            std::vector<std::size_t> order(k);
            std::iota(order.begin(), order.end(), 0);
            auto dist = [&](std::size_t i) { return toGoal[i][static_cast<std::size_t>(grid.index(starts[i]))]; };
            if (order_ == 1)
                std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist(a) > dist(b); });
            else if (order_ == 2)
                std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist(a) < dist(b); });

            SpaceTimeReservations reservations(grid);
            std::vector<std::vector<Cell>> paths(k);
            for (std::size_t idx = 0; idx < k; ++idx)
            {
                const std::size_t agent = order[idx];
                const auto r = spaceTimeSearch(grid, reservations, starts[agent], (*goals)[agent], toGoal[agent],
                                               [&ptc] { return ptc.eval(); });
                lowExpanded_ += static_cast<long>(r.expanded);
                if (r.stopped)
                    return ob::PlannerStatus::TIMEOUT;
                if (!r.path)
                {
                    failedAgent_ = static_cast<int>(agent);
                    OMPL_INFORM("%s: agent %zu (priority %zu) finds no path around the agents before it",
                                getName().c_str(), agent, idx);
                    return ob::PlannerStatus::ABORT;
                }
                paths[agent] = *r.path;
                reservations.reserve(paths[agent]);
                ++planned_;
            }
            addJointSolution(si_, pdef_, paths, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(PrioritizedPlanning,
                       (fleet::planners::PlannerInfo{
                           "PrioritizedPlanning",
                           "collision-free by construction; suboptimal and incomplete (ABORT when an agent is blocked)",
                           fleet::planners::PlannerSpace::Joint, false,
                           [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                               return std::make_shared<fleet::planners::PrioritizedPlanning>(si);
                           }}));
