/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SEARCH_SAFEINTERVALTABLE_
#define FLEET_PLANNERS_SEARCH_SAFEINTERVALTABLE_

#include <limits>
#include <utility>
#include <vector>

#include "planners/mapf/GridGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A maximal run of steps [lo, hi] during which a cell is free of reserved paths (hi = kForever:
            free from lo on). */
        struct SafeInterval
        {
            static constexpr int kForever = std::numeric_limits<int>::max();
            int lo;
            int hi;
        };

        /** \brief The paths planned so far as safe intervals per cell (Phillips and Likhachev, "SIPP: Safe Interval
            Path Planning for Dynamic Environments", ICRA 2011): the same rules as ReservationTable (a reserved
            path claims its cell at every step before its arrival, forbids the swap of each of its moves, and holds
            its goal from its arrival on, forever), stored as the reserved steps of each cell (sorted) and the moves
            they forbid, so memory grows with the reserved steps, not with cells x horizon. With a \e window W >= 0
            (windowed planning, Li et al., "Lifelong Multi-Agent Path Finding in Large-Scale Warehouses", AAAI
            2021) only the steps 0 .. W are reserved: a vertex at t <= W, a move between t and t + 1 <= W, and a
            goal reached at t <= W held until W; later steps are free. */
        class SafeIntervalTable
        {
        public:
            /** \brief An empty table for \e cellCount cells; \e window < 0: no window. */
            explicit SafeIntervalTable(int cellCount, int window = -1);

            /** \brief Empties the table, keeping its cell count and window: the cost is that of the cells reserved
                since the last clear, not of the whole map, so one table can serve many rounds of planning. */
            void clear();
            /** \brief Claims \e path (cell indices, one per step from t = 0; the last cell is held as above). */
            void reserve(const CellPath &path);
            /** \brief Releases a path reserved before (the same cells and steps); the table is then as if it had
                never been reserved. */
            void release(const CellPath &path);

            /** \brief The safe intervals of \e cell, in increasing order, into \e out. */
            void intervals(int cell, std::vector<SafeInterval> &out) const;
            /** \brief The same, kept per cell until a reservation or release changes the cell: valid until then
                (not safe to call from several threads at once). */
            const std::vector<SafeInterval> &intervals(int cell) const;
            /** \brief Whether a reserved path moves \e to -> \e from between \e t and t + 1 (so from -> to at t
                would swap with it). */
            bool moveForbidden(int from, int to, int t) const;
            /** \brief Reserved (cell, step) pairs plus forbidden moves: the table's size. */
            std::size_t size() const
            {
                return size_;
            }
            int window() const
            {
                return window_;
            }

        private:
            void occupy(int cell, int t, int delta);
            void forbid(int from, int to, int t, int delta);
            void touch(int cell);
            int window_;
            /** Per cell: reserved steps, sorted, with the number of paths reserving each. */
            std::vector<std::vector<std::pair<int, int>>> occupied_;
            /** Per cell: the first step from which a reserved path holds it forever (kForever: none). */
            std::vector<int> heldFrom_;
            /** Per cell \e from: (t, to, count) of the moves from -> to at t that would swap with a reserved one. */
            struct Forbidden
            {
                int t;
                int to;
                int count;
            };
            std::vector<std::vector<Forbidden>> forbidden_;
            mutable std::vector<std::vector<SafeInterval>> cache_;  ///< per cell, valid when cached_
            mutable std::vector<char> cached_;
            std::size_t size_{0};
            std::vector<int> touched_;  ///< cells reserved since the last clear
            std::vector<char> isTouched_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
