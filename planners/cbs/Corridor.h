/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_CORRIDOR_
#define FLEET_PLANNERS_CBS_CORRIDOR_

#include <map>
#include <utility>
#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/AgentConstraints.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A stretch of a corridor between two of its cells: its inside cells all have degree 2. */
        struct CorridorStretch
        {
            int from{0};           ///< position of end[0] on the corridor
            int to{0};             ///< position of end[1]
            int end[2]{-1, -1};    ///< the end cells
            int inner[2]{-1, -1};  ///< the cell next to end[i] inside the stretch
            int length() const
            {
                return to - from;
            }
        };

        /** \brief A corridor of a grid graph (Li et al., "New techniques for pairwise symmetry breaking in
            multi-agent path finding", ICAPS 2020): a maximal chain of cells of degree 2 (the interior) between two
            distinct end cells of another degree. Two agents cannot pass each other inside it, nor inside any
            stretch of it. */
        struct Corridor
        {
            std::vector<int> cells;  ///< the first end, the interior in order, the second end

            int length() const
            {
                return static_cast<int>(cells.size()) - 1;
            }
            /** \brief Index of \e cell in \e cells, -1 when not on the corridor. */
            int position(int cell) const;
            /** \brief The stretch between positions \e from < \e to. */
            CorridorStretch stretch(int from, int to) const;
        };

        /** \brief The corridor whose interior holds \e cell; false when \e cell has not degree 2, or its chain is a
            cycle, or the two ends coincide. */
        bool findCorridor(const GridGraph &graph, int cell, Corridor &out);

        /** \brief A lower bound on the earliest step at which an agent on \e start at step 0 can stand on
            \e target under the vertex, edge and barrier constraints of \e constraints (the others can only delay
            it): A* over (cell, step) with \e toTarget, the BFS distances to \e target, as the heuristic; exact
            unless it gives up after \e maxExpansions and answers the smallest open f. -1 when it never can. */
        int earliestArrival(const GridGraph &graph, int start, int target, const std::vector<int> &toTarget,
                            const AgentConstraints &constraints, long maxExpansions = 4096);

        /** \brief Cached distance tables about corridor ends: the plain BFS distance to an end, and the earliest
            step at which an agent can first stand on an end without arriving from the corridor (a lower bound:
            one more than the distance, avoiding the end, to one of its outside neighbours; 0 on the end). */
        class CorridorDistances
        {
        public:
            explicit CorridorDistances(const GridGraph &graph) : graph_(graph)
            {
            }
            /** \brief BFS moves from every cell to \e end (-1 when unreachable). */
            const std::vector<int> &distances(int end);
            /** \brief Earliest first visit of \e end from \e cell not coming from \e inner (-1 when impossible). */
            int bypass(int end, int inner, int cell);

        private:
            const GridGraph &graph_;
            std::map<int, std::vector<int>> distance_;
            std::map<std::pair<int, int>, std::vector<int>> bypass_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
