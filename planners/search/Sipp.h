/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_SIPP_
#define FLEET_PLANNERS_SEARCH_SIPP_

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "planners/mapf/GridGraph.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A cell's safe intervals as a search reads them: a view of the table's own, valid while the table
            is unchanged. */
        struct IntervalSpan
        {
            const SafeInterval *data{nullptr};
            std::size_t count{0};
            const SafeInterval *begin() const
            {
                return data;
            }
            const SafeInterval *end() const
            {
                return data + count;
            }
            std::size_t size() const
            {
                return count;
            }
            bool empty() const
            {
                return count == 0;
            }
            const SafeInterval &operator[](std::size_t i) const
            {
                return data[i];
            }
            const SafeInterval &front() const
            {
                return data[0];
            }
            const SafeInterval &back() const
            {
                return data[count - 1];
            }
        };

        /** \brief Scratch memory a caller can keep between many sipp() and sipps() calls on one graph: per cell, its
            safe intervals once read and the index of its first state, reset in O(1) by a generation stamp, and the
            best node per state, so repeated searches allocate nothing once the buffers have grown. */
        struct SippWorkspace
        {
            struct CellRecord
            {
                std::uint32_t stamp{0};  // generation that read the intervals
                int firstState{0};       // index of the cell's first state in best
                IntervalSpan intervals;  // the table's, unchanged during a search
            };
            std::vector<CellRecord> cells;
            std::vector<int> best;  // per state: node of its earliest arrival so far (sipps: its newest), -1
            std::uint32_t generation{0};

            /** \brief Starts a search on a graph of \e cellCount cells: no cell has been read yet. */
            void begin(std::size_t cellCount);
            /** \brief The record of \e cell, its safe intervals read from \e table on first use in this search,
                with one state slot per interval, or with \e gaps one per interval and per run of reserved steps
                around them (2 n + 1 slots for n intervals). */
            const CellRecord &recordOf(const SafeIntervalTable &table, int cell, bool gaps = false);
        };

        /** \brief One single-agent query against reserved paths: from \e start at t = 0 to \e goal, where it stays,
            with \e distances[c] = exact static distance from c to the goal (the heuristic; -1 = unreachable). */
        struct SippQuery
        {
            int start{0};
            int goal{0};
            const std::vector<int> *distances{nullptr};
            const SafeIntervalTable *reservations{nullptr};
            /** \brief Paths costing more are not wanted: states with f above it are pruned (found = false then
                means no path within the limit). */
            int costLimit{std::numeric_limits<int>::max()};
            SippWorkspace *workspace{nullptr};  ///< optional; speeds up repeated searches
        };

        /** \brief The path of an interval search: the chain of \e nodes (each with a cell, its arrival t and its
            parent, -1 at the start) that ends at \e idx, waiting in each cell until the departure to the next. */
        template <typename Node>
        CellPath pathOfChain(const std::vector<Node> &nodes, int idx)
        {
            std::vector<int> chain;
            for (int i = idx; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent)
                chain.push_back(i);
            CellPath p;
            for (auto k = chain.size(); k-- > 0;)
            {
                const Node &n = nodes[static_cast<std::size_t>(chain[k])];
                if (!p.empty())
                    while (static_cast<int>(p.size()) < n.t)
                        p.push_back(p.back());  // wait until the departure at n.t - 1
                p.push_back(n.cell);
            }
            return p;
        }

        /** \brief Safe interval path planning (Phillips and Likhachev, ICRA 2011) on the 4-connected grid graph with
            unit steps: A* over (cell, safe interval) states, each reached at its earliest arrival (waiting is free
            inside an interval), moves into a neighbour's interval at the first departure that leaves both
            intervals safe and does not swap with a reserved move. The agent finishes on its goal's last, unbounded
            interval. f = max(t + distance, start of the goal's unbounded interval); ties go to the state nearer the
            goal (among equal t + distance the later arrival; when the goal is free only late, the search runs
            toward it along that plateau instead of expanding every state below it). The
            path's cost is optimal against the reservations (the same as spaceTimeAStar's under the equivalent
            ReservationTable), and the search is finite: an unsolvable query ends with found = false. Memory
            grows with the states visited, which are at most the safe intervals. \e stop is polled every 128
            expansions. */
        SpaceTimeResult sipp(const GridGraph &graph, const SippQuery &query, const std::function<bool()> &stop = {});
    }  // namespace planners
}  // namespace fleet

#endif
