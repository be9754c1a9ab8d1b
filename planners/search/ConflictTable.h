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
            the focal heuristic of ECBS (Barer et al. 2014). Dense per time step (one byte per cell for occupancy
            and one per cell and direction for moves); an agent on its goal after arrival is held there forever.
            Goals are assumed pairwise distinct (the instance pre-check guarantees it). */
        class ConflictTable
        {
        public:
            explicit ConflictTable(const GridGraph &graph);

            void add(const CellPath &path);
            void remove(const CellPath &path);

            /** \brief Other agents on \e cell at step \e t (counting one holding its goal). */
            int vertex(int cell, int t) const
            {
                int n = t < layers() ? occupancy_[static_cast<std::size_t>(t)][static_cast<std::size_t>(cell)] : 0;
                return n + (t >= holdFrom_[static_cast<std::size_t>(cell)] ? 1 : 0);
            }
            /** \brief Other agents moving to -> from between \e t and t + 1 (a swap with from -> to). */
            int swap(int from, int to, int t) const
            {
                if (t >= layers() - 1)
                    return 0;
                const int d = graph_.direction(to, from);
                return d < 0 ? 0 : moves_[static_cast<std::size_t>(t)][static_cast<std::size_t>(4 * to + d)];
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
            int layers() const
            {
                return static_cast<int>(occupancy_.size());
            }
            void ensureLayers(int count);
            void update(const CellPath &path, int delta);

            const GridGraph &graph_;
            std::vector<std::vector<std::uint8_t>> occupancy_;
            std::vector<std::vector<std::uint8_t>> moves_;
            std::vector<int> holdFrom_;
            std::vector<int> visits_;  // per cell: entries in occupancy_ (so visitsAfter can skip unvisited cells)
            std::vector<int> lengthCount_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
