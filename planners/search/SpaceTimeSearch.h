/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_SPACETIMESEARCH_
#define FLEET_PLANNERS_SEARCH_SPACETIMESEARCH_

#include <cstdint>
#include <functional>
#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/AgentConstraints.h"
#include "planners/search/ConflictTable.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Scratch memory a caller can keep between many low-level searches on one graph: the node pool
            and an open-addressing hash table of the visited space-time states, reset in O(1) by a generation stamp
            and grown (doubled) when half full, so its size follows the states a search visits, not cells x
            horizon, and a search never stops for a set-up. */
        struct SpaceTimeWorkspace
        {
            struct NodeRecord
            {
                int cell;
                int t;  // = g: every action, waits included, costs 1
                int f;
                int conflicts;
                int moves;  // moves (not waits) so far, counted only with SpaceTimeQuery::preferFewerMoves
                int parent;
                bool terminal;  // "finish here": the goal reached for good
                bool dead;      // expanded or superseded by a better node of the same state
            };
            struct StateSlot
            {
                std::uint64_t key;    // (step << 32) | cell
                std::uint32_t stamp;  // generation that last wrote it (0: never)
                int node;             // node index, or -(index + 2) once closed
            };
            std::vector<NodeRecord> nodes;
            std::vector<StateSlot> slots;  // size a power of two (or empty)
            std::size_t used{0};           // slots of the current generation
            std::uint32_t generation{0};
        };

        /** \brief One single-agent space-time query: from \e start at t = 0 to \e goal, where it stays, under
            \e constraints, with \e distances[c] = exact static distance from c to the goal (the heuristic;
            -1 = unreachable). The constraints come from a CBS node (AgentConstraints filled by the high level)
            or from the paths planned before (ReservationTable::constraints(), prioritized planning): both are
            the same kind of constraint. \e avoid, when given, holds the other agents' paths: ties are broken
            toward fewer conflicts with them (A*), or it is the focal heuristic (focal search). */
        struct SpaceTimeQuery
        {
            int start{0};
            int goal{0};
            const std::vector<int> *distances{nullptr};
            const AgentConstraints *constraints{nullptr};
            const ConflictTable *avoid{nullptr};
            SpaceTimeWorkspace *workspace{nullptr};  ///< optional; speeds up repeated searches
            /** \brief f = max(t + distance, earliest finish on the goal) instead of t + distance: still admissible
                and consistent, so the cost stays optimal, and when the goal is held by the constraints until a
                late step (a reserved path passing it) the deeper-first tie-break runs along that plateau instead
                of expanding every state below it. Off for the CBS and ECBS low levels. */
            bool boundByEarliestFinish{false};
            /** \brief Among states of equal f, conflicts and depth, prefer (in the A* order and when two nodes reach
                one state) the one reached with fewer moves, i.e. waits before moves. Off for CBS and ECBS. */
            bool preferFewerMoves{false};
            /** \brief Count, in a path's conflicts, the avoided paths' visits of the goal after the arrival (the agent
                then stands in their way). Off for the ECBS low level: with it, the focal search keeps looking for a
                later, conflict-free arrival within the bound, which costs many expansions and lengthens the path,
                while the high level resolves such a conflict with one split. */
            bool countGoalVisitsAfterArrival{true};
        };

        struct SpaceTimeResult
        {
            bool found{false};
            bool stopped{false};
            CellPath path;      ///< index = time step, ends at the final arrival on the goal
            int lowerBound{0};  ///< a lower bound on the optimal cost under the constraints (focal: f_min)
            int conflicts{0};   ///< conflicts of \e path with the avoided paths, goal holding included
            long expanded{0};
        };

        /** \brief Space-time A* with vertex, edge and goal-holding constraints (the CBS low level, Sharon et al.
            2015): optimal cost; among optimal paths the fewest conflicts with \e avoid (lexicographic A* on
            (cost, conflicts)); then deeper states first. States after the last step any constraint or avoided
            path mentions are merged per cell, so the search is finite and an unsolvable query ends with
            found = false. \e stop is polled every 1,024 expansions. */
        SpaceTimeResult spaceTimeAStar(const GridGraph &graph, const SpaceTimeQuery &query,
                                       const std::function<bool()> &stop = {});

        /** \brief Focal search (Pearl and Kim 1982; the ECBS low level, Barer et al. 2014): expands, among open
            states with f <= w * f_min, the one with the fewest conflicts with \e avoid. The path costs at most
            w times the optimum under the constraints; lowerBound is f_min when it was found. */
        SpaceTimeResult spaceTimeFocal(const GridGraph &graph, const SpaceTimeQuery &query, double w,
                                       const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
