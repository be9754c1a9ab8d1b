/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PMCBS_PMCBSSOLVER_
#define FLEET_PLANNERS_PMCBS_PMCBSSOLVER_

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/Grid.h"
#include "planners/pmcbs/RegionRefinement.h"
#include "planners/pmcbs/RegionTimeTypes.h"
#include "planners/regions/RegionGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief One robot of a PM-CBS problem. Times are in steps (one cell move per step). */
        struct PmcbsRobot
        {
            Cell start;
            Cell goal;
            /** \brief The robot may not leave its start cell before this step. */
            int earliestStart{0};
            /** \brief Steps it stays on the goal cell after arriving (service time Delta_j of the task). */
            int service{0};
            /** \brief Priority order (§III-D): earlier deadline first, then higher utility, then lower index. */
            double deadline{std::numeric_limits<double>::infinity()};
            double utility{0.0};
        };

        struct PmcbsOptions
        {
            /** \brief Wall-clock budget in seconds (<= 0: none; then only \e stop ends the search). */
            double timeLimit{1.0};
            /** \brief Steps a region stays reserved after a robot left it (1 forbids swaps across boundaries). */
            int margin{1};
            /** \brief The plan starts at this step; robots are in their start regions from then on. */
            int now{0};
            /** \brief Robots stay on their goal forever (MAPF convention) instead of leaving after the service. */
            bool holdGoalForever{false};
            /** \brief Focal weight of the high level: expands, among nodes whose cost is within w times the best,
                the one with fewest conflicts (w = 1: best first on cost). */
            double focalWeight{2.0};
            /** \brief Branch on the conflict's whole overloaded interval (the paper's "during interval"), or on its
                first step only (slower, but every solution stays in some branch). */
            bool intervalConstraints{true};
            /** \brief Replanned robots first try to keep out of everyone else's stays (then of the robots of higher
                priority only, then only their constraints), so most conflicts never arise. */
            bool avoidOthers{true};
        };

        enum class PmcbsStatus
        {
            Solved,
            Timeout,     ///< the time limit or the termination condition fired first
            Unsolvable,  ///< proved: a goal cannot be reached, or goals held forever overfill a region
            Exhausted,   ///< no node left; with intervalConstraints this is no proof of unsolvability
            /** \brief Not searched: more robots than the regions hold at once (RegionGraph::capacitySum()), so the
                start configuration already overfills them; size the graph for the fleet
                (RegionGraphOptions::fleetSize) or lower its cellsPerRobot. */
            OverCapacity
        };

        const char *pmcbsStatusName(PmcbsStatus status);

        /** \brief What PM-CBS hands the execution loop for one robot. */
        struct PmcbsRobotPlan
        {
            /** \brief Regions in order with [tIn, tOut) stays (tOut of the last one: end of service, or kForever). */
            std::vector<RegionVisit> regions;
            /** \brief The refined cell path, one entry per step from the plan's start to the arrival on the goal. */
            std::vector<TimedCell> cells;
            /** \brief Step of arrival on the goal cell. */
            int arrival{0};
        };

        struct PmcbsResult
        {
            PmcbsStatus status{PmcbsStatus::Timeout};
            std::string message;
            std::vector<PmcbsRobotPlan> plans;  ///< in robot order; empty unless solved
            /** \brief Per region, the robots in the order they enter it (a robot appears once per stay). Execution
                lets a robot into a region only after those before it have left. */
            std::vector<std::vector<int>> entryOrder;
            /** \brief Robot indices, highest priority first. */
            std::vector<int> priorityOrder;
            std::size_t highLevelExpanded{0};
            std::size_t lowLevelExpanded{0};
            int sumOfArrivals{0};  ///< sum over robots of (arrival - earliestStart)
            int makespan{0};       ///< latest arrival
            double seconds{0.0};
        };

        /** \brief Robot indices sorted by priority: earlier deadline, then higher utility, then lower index. */
        std::vector<int> pmcbsPriorityOrder(const std::vector<PmcbsRobot> &robots);

        /** \brief PM-CBS (paper §III-D, §III-E): conflict-based search over region-time plans on \e graph (built from
            the planning grid), with a safe-interval low level that honours the constraints, a priority order that
            orders the root plans and the branching, and the grid refinement of each robot's region sequence into
            timed cells. \e stop, when given, is polled between high-level expansions (an OMPL termination
            condition). A fleet larger than the graph's capacity sum is refused at once (OverCapacity); a crowded
            one (capacity sum below RegionGraphOptions::capacityHeadroom x fleet) is searched in phases from roots
            whose unplanned robots hold their start regions longer. Throws InputError for starts or goals that are
            blocked or outside the grid, and for two robots that start on the same cell. */
        PmcbsResult solvePmcbs(const RegionGraph &graph, const std::vector<PmcbsRobot> &robots,
                               const PmcbsOptions &options = {}, const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
