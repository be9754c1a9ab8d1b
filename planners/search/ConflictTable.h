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
            the focal heuristic of ECBS (Barer et al. 2014). Per time step a row of blocks of 8 consecutive cells
            (for each cell the paths standing on it and the paths leaving it in each direction), a block allocated
            when a path first passes one of its cells at that step: O(1) queries, and memory and set-up follow the
            paths, not cells x horizon. An agent on its goal after arrival is held there forever. Goals are
            assumed pairwise distinct (the instance pre-check guarantees it). */
        class ConflictTable
        {
        public:
            explicit ConflictTable(const GridGraph &graph);

            void add(const CellPath &path);
            void remove(const CellPath &path);
            /** \brief Makes the table hold exactly the paths (->cells) of \e next, where \e held lists the ones it
                holds now (nullptr: none; updated): only the entries that differ are removed and added, so a
                search that moves between nodes sharing most paths pays only for the changed ones. */
            template <typename Held, typename Next>
            void hold(std::vector<Held> &held, const std::vector<Next> &next)
            {
                for (std::size_t i = 0; i < next.size(); ++i)
                    if (held[i] != next[i])
                    {
                        if (held[i] != nullptr)
                            remove(held[i]->cells);
                        add(next[i]->cells);
                        held[i] = next[i];
                    }
            }

            /** \brief Other agents on \e cell at step \e t (counting one holding its goal). */
            int vertex(int cell, int t) const
            {
                const Block *b = blockAt(cell, t);
                const int n = b != nullptr ? b->stand[static_cast<std::size_t>(cell) & kMask] : 0;
                return n + (t >= holdFrom_[static_cast<std::size_t>(cell)] ? 1 : 0);
            }
            /** \brief Other agents moving to -> from between \e t and t + 1 (a swap with from -> to). */
            int swap(int from, int to, int t) const
            {
                const int d = graph_.direction(to, from);
                if (d < 0)
                    return 0;
                const Block *b = blockAt(to, t);
                return b != nullptr ? b->move[4 * (static_cast<std::size_t>(to) & kMask) + static_cast<std::size_t>(d)]
                                    : 0;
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
            static constexpr int kBlockBits = 3;
            static constexpr std::size_t kMask = (std::size_t(1) << kBlockBits) - 1;
            struct Block
            {
                std::uint16_t stand[kMask + 1];       ///< paths on the cell at the step
                std::uint16_t move[4 * (kMask + 1)];  ///< paths leaving the cell in direction d at the step
            };
            const Block *blockAt(int cell, int t) const
            {
                if (t < 0 || t >= static_cast<int>(rows_.size()))
                    return nullptr;
                const std::vector<int> &row = rows_[static_cast<std::size_t>(t)];
                if (row.empty())
                    return nullptr;
                const int b = row[static_cast<std::size_t>(cell) >> kBlockBits];
                return b < 0 ? nullptr : &blocks_[static_cast<std::size_t>(b)];
            }
            Block &blockFor(int cell, int t);
            void update(const CellPath &path, int delta);

            const GridGraph &graph_;
            std::vector<std::vector<int>> rows_;  ///< [t][cell >> kBlockBits]: index into blocks_, -1 = none
            std::vector<Block> blocks_;
            std::vector<int> holdFrom_;
            std::vector<int> visits_;  ///< per cell: stand entries over all steps (visitsAfter skips unvisited cells)
            std::vector<int> lengthCount_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
