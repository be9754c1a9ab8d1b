#ifndef FLEET_ALLOCATION_EXECUTION_ACTIONDEPENDENCYGRAPH_
#define FLEET_ALLOCATION_EXECUTION_ACTIONDEPENDENCYGRAPH_

#include <cstddef>
#include <utility>
#include <vector>

#include "core/Grid.h"

namespace fleet::execution
{
    /** \brief The action dependency graph (ADG) of a timed multi-robot cell plan, after W. Hönig, S. Kiesel,
        A. Tinka, J. W. Durham, N. Ayanian, "Persistent and Robust Execution of MAPF Schedules in Warehouses",
        IEEE Robotics and Automation Letters 4(2), 2019.

        Robot r's route is a sequence of cells; move k takes it from route[k] to route[k + 1]. Each route cell has
        the planned step at which the robot reaches it. The graph's nodes are the moves, and move k of robot r may
        start only when every move it depends on has completed:
        - type 1: r's own move k - 1;
        - type 2: for the cell route[k + 1] it enters, the move out of that cell of the robot whose visit to the
          cell comes just before r's in the plan's time order (visits ordered by planned arrival step, then robot).
        A visit whose robot never leaves the cell in the plan (its route ends there) holds every later visit of the
        cell until the next plan. Delays of any size therefore keep the plan's order of entry into every cell, and
        at every moment each cell is held by at most one robot (from the start of the move into it until the end of
        the move out of it), whatever the timing: no two robots in one cell, no two robots swapping along an edge.
        An acyclic graph (a plan without vertex or swap conflicts and without rotations of three or more robots
        moving together) also never deadlocks. */
    class ActionDependencyGraph
    {
    public:
        /** \brief A move: robot and move index. */
        using MoveId = std::pair<int, std::size_t>;

        /** \brief \e routes[r]: the cells of robot r, the cell it holds first; \e steps[r][k]: planned step of
            reaching routes[r][k]. \e startedMoves[r] (empty: all 0): leading moves of r already started when the
            plan is issued (they keep their place: they depend on nothing), \e completedMoves[r] (empty: all 0, at
            most startedMoves[r]) those of them already completed, so that a plan kept from an earlier graph keeps
            its progress. Throws std::logic_error for an empty route, a steps list of another length or more
            completed than started moves. */
        void build(std::vector<std::vector<Cell>> routes, const std::vector<std::vector<int>> &steps,
                   const std::vector<int> &startedMoves = {}, const std::vector<int> &completedMoves = {});

        std::size_t robotCount() const
        {
            return routes_.size();
        }
        const std::vector<Cell> &route(int robot) const
        {
            return routes_[static_cast<std::size_t>(robot)];
        }
        /** \brief Number of moves of \e robot (route length - 1). */
        std::size_t moveCount(int robot) const
        {
            return route(robot).size() - 1;
        }
        /** \brief Moves of \e robot started so far (the next one to start is this index). */
        std::size_t started(int robot) const
        {
            return started_[static_cast<std::size_t>(robot)];
        }
        /** \brief Moves of \e robot completed so far. */
        std::size_t completed(int robot) const
        {
            return completed_[static_cast<std::size_t>(robot)];
        }
        /** \brief The type-2 dependencies of a move (other robots' moves out of the cell it enters). A dependency on
            move moveCount(q) of robot q stands for "q never leaves the cell in this plan". */
        const std::vector<MoveId> &crossDependencies(int robot, std::size_t move) const
        {
            return deps_[static_cast<std::size_t>(robot)][move];
        }

        /** \brief May \e move of \e robot start now: it is the robot's next move, its previous move has completed,
            and every move it depends on has completed. */
        bool ready(int robot, std::size_t move) const;
        /** \brief Starts \e move of \e robot if ready() (true), or reports that it already started (true). */
        bool tryStart(int robot, std::size_t move);
        /** \brief Records that \e move of \e robot (already started) has completed: the robot is in route[move + 1]. */
        void complete(int robot, std::size_t move);

        /** \brief The cell \e robot is committed to: the target of its last started move, else its first cell. */
        Cell committedCell(int robot) const
        {
            return route(robot)[started(robot)];
        }
        /** \brief True when \e robot has a started move that has not completed (it is between two cells). */
        bool inFlight(int robot) const
        {
            return completed(robot) < started(robot);
        }
        /** \brief True when the graph has no cycle (Kahn's algorithm over both edge types). */
        bool acyclic() const;

    private:
        std::vector<std::vector<Cell>> routes_;
        std::vector<std::vector<std::vector<MoveId>>> deps_;  ///< per robot, per move: type-2 dependencies
        std::vector<std::size_t> started_, completed_;
    };
}  // namespace fleet::execution

#endif
