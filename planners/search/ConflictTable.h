/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_CONFLICTTABLE_
#define FLEET_PLANNERS_SEARCH_CONFLICTTABLE_

#include <cstdint>
#include <limits>
#include <vector>

#include "planners/mapf/GridGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Where the other agents' current paths are, so a low-level search can count the conflicts a
            candidate path would have with them: the conflict avoidance table of ICBS (Boyarski et al. 2015) and
            the focal heuristic of ECBS (Barer et al. 2014). Sparse: per cell, the sorted list of the steps at
            which paths stand on it or leave it (with the direction), so memory and set-up follow the paths' length,
            not cells x horizon; an agent on its goal after arrival is held there forever. Goals are assumed
            pairwise distinct (the instance pre-check guarantees it). */
        class ConflictTable
        {
        public:
            explicit ConflictTable(const GridGraph &graph);

            void add(const CellPath &path);
            void remove(const CellPath &path);

            /** \brief Other agents on \e cell at step \e t (counting one holding its goal). */
            int vertex(int cell, int t) const
            {
                return count(cell, t, kStand) + (t >= holdFrom_[static_cast<std::size_t>(cell)] ? 1 : 0);
            }
            /** \brief Other agents moving to -> from between \e t and t + 1 (a swap with from -> to). */
            int swap(int from, int to, int t) const
            {
                const int d = graph_.direction(to, from);
                return d < 0 ? 0 : count(to, t, d);
            }
            /** \brief Conflicts of moving from -> to, arriving at step t + 1. */
            int moveConflicts(int from, int to, int t) const
            {
                return vertex(to, t + 1) + (from != to ? swap(from, to, t) : 0);
            }
            /** \brief Visits by other agents of \e cell at steps after \e t (an agent finishing there at t would be
                run over by each). */
            int visitsAfter(int cell, int t) const;
            /** \brief One past the last step at which any added path is not yet holding its goal. */
            int horizon() const;

        private:
            static constexpr int kStand = -1;  ///< Entry::what of a path standing on the cell
            struct Entry
            {
                int t;
                int what;  ///< kStand, or the direction (GridGraph::direction) of the move leaving the cell at t
                int count;
            };
            static bool before(const Entry &e, int t, int what)
            {
                return e.t < t || (e.t == t && e.what < what);
            }
            int count(int cell, int t, int what) const
            {
                const std::vector<Entry> &list = entries_[static_cast<std::size_t>(cell)];
                if (list.empty() || list.back().t < t)
                    return 0;
                // Binary search: cells on busy aisles hold hundreds of entries.
                std::size_t lo = 0, hi = list.size();
                while (lo < hi)
                {
                    const std::size_t mid = (lo + hi) / 2;
                    if (before(list[mid], t, what))
                        lo = mid + 1;
                    else
                        hi = mid;
                }
                return lo < list.size() && list[lo].t == t && list[lo].what == what ? list[lo].count : 0;
            }
            void bump(int cell, int t, int what, int delta);
            void update(const CellPath &path, int delta);

            const GridGraph &graph_;
            std::vector<std::vector<Entry>> entries_;  ///< per cell, sorted by (t, what)
            std::vector<int> holdFrom_;
            std::vector<int> lengthCount_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
