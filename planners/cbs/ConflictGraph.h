/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_CONFLICTGRAPH_
#define FLEET_PLANNERS_CBS_CONFLICTGRAPH_

#include <utility>
#include <vector>

namespace fleet
{
    namespace planners
    {
        /** \brief Size of a minimum vertex cover of the undirected graph with edges \e edges (vertex ids are
            arbitrary ints): the CG heuristic of Felner et al. 2018 (ICAPS), where vertices are agents and edges
            join agents with a cardinal conflict; each edge forces one of its agents to pay at least one more step,
            so the cover size is an admissible high-level heuristic. Exact branch and bound per connected
            component; a component with more than \e exactLimit edges gets the size of a greedy maximal matching,
            which is still a lower bound. */
        int minimumVertexCover(const std::vector<std::pair<int, int>> &edges, int exactLimit = 64);
    }  // namespace planners
}  // namespace fleet

#endif
