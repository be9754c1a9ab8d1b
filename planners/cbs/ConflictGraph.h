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

        /** \brief An edge of a weighted dependency graph: agents \e a and \e b together cost at least \e weight
            more than their individual optima. */
        struct WeightedEdge
        {
            int a;
            int b;
            int weight;
        };

        /** \brief Minimum total of integer vertex values x >= 0 with x_a + x_b >= weight on every edge: the edge-
            weighted minimum vertex cover of the WDG heuristic (Li, Felner, Boyarski, Ma, Koenig, "Improved
            heuristics for multi-agent path finding with conflict-based search", IJCAI 2019), admissible because
            x_i bounds the extra cost agent i must pay. Exact branch and bound for components of at most
            \e exactLimit vertices; larger components get the larger of two lower bounds, the weight of a greedy
            matching and the unweighted cover of their edges. Duplicate edges keep their largest weight. */
        int minimumWeightedVertexCover(const std::vector<WeightedEdge> &edges, int exactLimit = 12);
    }  // namespace planners
}  // namespace fleet

#endif
