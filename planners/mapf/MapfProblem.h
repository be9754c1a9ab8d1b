/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_MAPF_MAPFPROBLEM_
#define FLEET_PLANNERS_MAPF_MAPFPROBLEM_

#include <map>
#include <string>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A MAPF instance on a grid: agent i goes from starts[i] to goals[i] (docs/mapf-model.md §1). */
        struct MapfProblem
        {
            OccupancyGrid grid;
            std::vector<Cell> starts;
            std::vector<Cell> goals;

            std::size_t agentCount() const
            {
                return starts.size();
            }
        };

        /** \brief How a MAPF run ended. */
        enum class MapfStatus
        {
            Solved,      ///< a plan that passed fleet's plan check
            Timeout,     ///< the time limit fired first
            Infeasible,  ///< proved unsolvable (bad start/goal, unreachable goal, shared goal, exhausted search)
            Failed       ///< an incomplete planner gave up, or a planner returned an invalid plan
        };

        /** \brief "solved", "timeout", "infeasible", "failed". */
        std::string toString(MapfStatus status);

        /** \brief What solveMapf returns. Paths follow the cost convention of docs/mapf-model.md §1.2: paths[i][t] is
           agent i's cell at step t for t = 0 .. c_i, ending on its goal at its last arrival (no trailing repeats). */
        struct MapfResult
        {
            MapfStatus status{MapfStatus::Failed};
            std::string message;  ///< why it is not solved, or empty
            std::vector<std::vector<Cell>> paths;
            long sumOfCosts{0};  ///< sum of c_i (0 unless solved)
            long makespan{0};    ///< max of c_i (0 unless solved)
            double runtimeSeconds{0.0};
            long highLevelExpanded{0};
            long lowLevelExpanded{0};
            double firstSolutionSeconds{-1.0};  ///< anytime planners: when the first plan was found, -1 otherwise
            /** \brief The planner's OMPL progress properties as it returned (name, as OMPL's benchmark log names
                them, to value). */
            std::map<std::string, std::string> progress;

            bool solved() const
            {
                return status == MapfStatus::Solved;
            }
        };
    }  // namespace planners
}  // namespace fleet

#endif
