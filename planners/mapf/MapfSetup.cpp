/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/MapfSetup.h"

#include <algorithm>

#include "planners/spaces/GridGoals.h"
#include "planners/spaces/GridValidity.h"
#include "planners/spaces/JointGridStateSpace.h"
#include "planners/spaces/SpaceTimeStateSpace.h"

namespace fleet
{
    namespace planners
    {
        int defaultHorizon(const MapfProblem &problem)
        {
            const long agents = static_cast<long>(std::max<std::size_t>(1, problem.agentCount()));
            const long bound = 2 * static_cast<long>(problem.grid.freeCount()) * (agents + 1);
            return static_cast<int>(std::min<long>(std::max<long>(bound, 4096), 1L << 26));
        }

        MapfOmplProblem makeOmplProblem(const MapfProblem &problem, PlannerSpace space)
        {
            auto grid = std::make_shared<const OccupancyGrid>(problem.grid);
            const int horizon = defaultHorizon(problem);
            ob::StateSpacePtr ss;
            if (space == PlannerSpace::Grid)
                ss = std::make_shared<GridStateSpace>(grid);
            else if (space == PlannerSpace::SpaceTime)
                ss = std::make_shared<SpaceTimeStateSpace>(grid, horizon);
            else
                ss = std::make_shared<JointGridStateSpace>(grid, problem.agentCount(), horizon);
            MapfOmplProblem out;
            out.si = std::make_shared<ob::SpaceInformation>(ss);
            setupGridSpaceInformation(out.si);
            out.pdef = std::make_shared<ob::ProblemDefinition>(out.si);
            ob::State *start = out.si->allocState();
            if (space == PlannerSpace::Grid)
            {
                start->as<GridStateSpace::StateType>()->setCell(problem.starts.at(0));
                out.pdef->setGoal(std::make_shared<CellGoal>(out.si, problem.goals.at(0)));
            }
            else if (space == PlannerSpace::SpaceTime)
            {
                start->as<SpaceTimeStateSpace::StateType>()->setCell(problem.starts.at(0));
                start->as<SpaceTimeStateSpace::StateType>()->setTime(0);
                out.pdef->setGoal(std::make_shared<CellGoal>(out.si, problem.goals.at(0)));
            }
            else
            {
                const auto *joint = ss->as<JointGridStateSpace>();
                for (std::size_t i = 0; i < problem.agentCount(); ++i)
                    start->as<JointGridStateSpace::StateType>()->setCell(i, problem.starts[i]);
                joint->setTime(start, 0);
                out.pdef->setGoal(std::make_shared<JointGoal>(out.si, problem.goals));
            }
            out.pdef->addStartState(start);
            out.si->freeState(start);
            return out;
        }

        std::vector<std::vector<Cell>> decodePath(const og::PathGeometric &path)
        {
            const ob::StateSpace &space = *path.getSpaceInformation()->getStateSpace();
            const GridSpaceKind kind = gridSpaceKind(space);
            std::vector<std::vector<Cell>> out;
            int expectedTime = 0;
            for (std::size_t k = 0; k < path.getStateCount(); ++k)
            {
                const ob::State *s = path.getState(k);
                const std::vector<Cell> cells = stateCells(space, s);
                if (out.empty())
                    out.resize(cells.size());
                int t = expectedTime;
                if (kind == GridSpaceKind::SpaceTime)
                    t = s->as<SpaceTimeStateSpace::StateType>()->time();
                else if (kind == GridSpaceKind::Joint)
                    t = space.as<JointGridStateSpace>()->time(s);
                for (std::size_t i = 0; i < cells.size(); ++i)
                {
                    // A gap in t is a wait on the previous cell.
                    while (!out[i].empty() && static_cast<int>(out[i].size()) < t)
                        out[i].push_back(out[i].back());
                    out[i].push_back(cells[i]);
                }
                expectedTime = t + 1;
            }
            for (auto &p : out)
                while (p.size() > 1 && p[p.size() - 2] == p.back())
                    p.pop_back();
            return out;
        }
    }  // namespace planners
}  // namespace fleet
