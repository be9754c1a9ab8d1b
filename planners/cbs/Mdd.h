/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_MDD_
#define FLEET_PLANNERS_CBS_MDD_

#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/AgentConstraints.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Multi-valued decision diagram of one agent (Sharon et al. 2013, used for conflict
            classification in ICBS, Boyarski et al. 2015): level t holds every cell the agent can occupy at step t
            on some path of exactly \e cost steps from start to goal under its constraints. A conflict is cardinal
            for an agent when its MDD has a single cell (a single move, for edge conflicts) at that step. */
        class Mdd
        {
        public:
            Mdd(const GridGraph &graph, int start, int goal, int cost, const std::vector<int> &distanceToGoal,
                const AgentConstraints &constraints);

            int cost() const
            {
                return static_cast<int>(levels_.size()) - 1;
            }
            /** \brief Cells at step t, sorted (the goal alone for t past the cost). */
            const std::vector<int> &level(int t) const
            {
                return levels_[static_cast<std::size_t>(t < cost() ? t : cost())];
            }
            /** \brief True when every optimal path is on \e cell at step t. */
            bool onlyCell(int t, int cell) const
            {
                const auto &l = level(t);
                return l.size() == 1 && l.front() == cell;
            }
            bool empty() const
            {
                return levels_.empty() || levels_.front().empty();
            }

        private:
            std::vector<std::vector<int>> levels_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
