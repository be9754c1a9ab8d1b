/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_MAPF_PATHCONFLICTS_
#define FLEET_PLANNERS_MAPF_PATHCONFLICTS_

#include <vector>

#include "planners/mapf/GridGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A conflict between two agents' paths under docs/mapf-model.md §1: both on \e cell at step t (vertex;
            one of them may be holding its goal), or a swapping \e cell -> \e cell2 (agent a) against \e cell2 ->
            \e cell (agent b) between t and t + 1 (edge). */
        struct PathConflict
        {
            enum Type
            {
                Vertex,
                Edge
            };
            int a{0};
            int b{0};
            Type type{Vertex};
            int cell{0};
            int cell2{0};
            int t{0};
        };

        /** \brief Agent \e i's cell at step t (its goal after its path ends). */
        inline int cellAt(const CellPath &p, int t)
        {
            return p[static_cast<std::size_t>(t) < p.size() ? static_cast<std::size_t>(t) : p.size() - 1];
        }

        /** \brief Appends every conflict between path \e pa of agent a and \e pb of agent b, in time order;
            stops after \e limit conflicts. \e window >= 0 (windowed planning): only vertex conflicts at steps
            0 .. window and swaps on moves that end by then. Returns how many were appended. */
        int appendConflicts(int a, const CellPath &pa, int b, const CellPath &pb, std::vector<PathConflict> &out,
                            int limit = 1 << 30, int window = -1);
    }  // namespace planners
}  // namespace fleet

#endif
