/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/SpaceTimeAStar.h"

#include <ompl/base/PlannerData.h>

#include "planners/mapf/GridGraph.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/search/SpaceTimeSearch.h"
#include "planners/spaces/GridGoals.h"
#include "planners/spaces/SpaceTimeStateSpace.h"

namespace fleet
{
    namespace planners
    {
        SpaceTimeAStar::SpaceTimeAStar(const ob::SpaceInformationPtr &si) : ob::Planner(si, "SpaceTimeAStar")
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            specs_.optimizingPaths = true;
            declareParam<double>("w", this, &SpaceTimeAStar::setWeight, &SpaceTimeAStar::getWeight, "1.:0.01:5.");
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(expanded_.load()); });
            addPlannerProgressProperty("high level expanded INTEGER", [] { return std::string("0"); });
        }

        void SpaceTimeAStar::setWeight(double w)
        {
            if (!(w >= 1.0))
                throw ompl::Exception(getName(), "w must be >= 1");
            weight_ = w;
        }

        void SpaceTimeAStar::setConstraints(std::vector<VertexConstraint> vertex, std::vector<EdgeConstraint> edge)
        {
            vertex_ = std::move(vertex);
            edge_ = std::move(edge);
        }

        void SpaceTimeAStar::setAvoidPaths(std::vector<std::vector<Cell>> paths)
        {
            avoid_ = std::move(paths);
        }

        void SpaceTimeAStar::clear()
        {
            ob::Planner::clear();
            expanded_ = 0;
            conflicts_ = 0;
        }

        void SpaceTimeAStar::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            data.properties["low level expanded INTEGER"] = std::to_string(expanded_.load());
            data.properties["conflicts with avoided paths INTEGER"] = std::to_string(conflicts_.load());
        }

        ob::PlannerStatus SpaceTimeAStar::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const auto *space = dynamic_cast<const SpaceTimeStateSpace *>(si_->getStateSpace().get());
            if (space == nullptr)
                throw ompl::Exception(getName(), "needs a SpaceTimeStateSpace");
            const ob::State *start = pis_.nextStart();
            if (start == nullptr)
                return ob::PlannerStatus::INVALID_START;
            const auto goal = goalCells(*pdef_);
            if (!goal || goal->size() != 1)
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            if (ptc.eval())
                return ob::PlannerStatus::TIMEOUT;
            const OccupancyGrid &grid = space->grid();
            if (grid.blocked(goal->front()))
                return ob::PlannerStatus::INVALID_GOAL;
            const GridGraph graph(grid);
            const int s = graph.index(start->as<SpaceTimeStateSpace::StateType>()->cell());
            const int g = graph.index(goal->front());
            const std::vector<int> distances = graph.distancesFrom(g);
            if (distances[static_cast<std::size_t>(s)] < 0)
            {
                OMPL_INFORM("%s: the goal cannot be reached from the start", getName().c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            }
            AgentConstraints constraints;
            for (const auto &v : vertex_)
                if (grid.inBounds(v.cell))
                    constraints.addVertex(graph.index(v.cell), v.t);
            for (const auto &e : edge_)
                if (grid.inBounds(e.from) && grid.inBounds(e.to))
                    constraints.addEdge(graph.index(e.from), graph.index(e.to), e.t);
            ConflictTable table(graph);
            for (const auto &p : avoid_)
            {
                CellPath cells;
                for (const Cell &c : p)
                    if (grid.inBounds(c))
                        cells.push_back(graph.index(c));
                if (!cells.empty())
                    table.add(cells);
            }
            SpaceTimeQuery q;
            q.start = s;
            q.goal = g;
            q.distances = &distances;
            q.constraints = &constraints;
            q.avoid = avoid_.empty() ? nullptr : &table;
            auto stop = [&ptc] { return ptc.eval(); };
            const SpaceTimeResult r =
                weight_ > 1.0 ? spaceTimeFocal(graph, q, weight_, stop) : spaceTimeAStar(graph, q, stop);
            expanded_ = r.expanded;
            if (r.stopped)
                return ob::PlannerStatus::TIMEOUT;
            if (!r.found)
                return ob::PlannerStatus::ABORT;
            conflicts_ = r.conflicts;
            if (static_cast<int>(r.path.size()) - 1 > space->horizon())
                return ob::PlannerStatus::ABORT;
            auto path = std::make_shared<og::PathGeometric>(si_);
            ob::State *state = si_->allocState();
            for (std::size_t t = 0; t < r.path.size(); ++t)
            {
                state->as<SpaceTimeStateSpace::StateType>()->setCell(graph.cell(r.path[t]));
                state->as<SpaceTimeStateSpace::StateType>()->setTime(static_cast<int>(t));
                path->append(state);
            }
            si_->freeState(state);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(SpaceTimeAStar,
                       (fleet::planners::PlannerInfo{
                           "SpaceTimeAStar",
                           "optimal single-agent path under vertex/edge/goal-holding constraints (w > 1: within w)",
                           fleet::planners::PlannerSpace::SpaceTime, true,
                           [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                           { return std::make_shared<fleet::planners::SpaceTimeAStar>(si); }}));
