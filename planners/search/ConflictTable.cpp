/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/ConflictTable.h"

#include <algorithm>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            constexpr int kNoHold = std::numeric_limits<int>::max();
        }

        ConflictTable::ConflictTable(const GridGraph &graph)
            : graph_(graph)
            , entries_(static_cast<std::size_t>(graph.cellCount()))
            , holdFrom_(static_cast<std::size_t>(graph.cellCount()), kNoHold)
        {
        }

        void ConflictTable::bump(int cell, int t, int what, int delta)
        {
            std::vector<Entry> &list = entries_[static_cast<std::size_t>(cell)];
            auto it = std::lower_bound(list.begin(), list.end(), t,
                                       [what](const Entry &e, int step) { return before(e, step, what); });
            if (it != list.end() && it->t == t && it->what == what)
            {
                it->count += delta;
                if (it->count == 0)
                    list.erase(it);
                return;
            }
            list.insert(it, Entry{t, what, delta});
        }

        void ConflictTable::update(const CellPath &path, int delta)
        {
            if (path.empty())
                return;
            const int last = static_cast<int>(path.size()) - 1;  // arrival step: held from here on
            for (int t = 0; t < last; ++t)
            {
                const int c = path[static_cast<std::size_t>(t)];
                bump(c, t, kStand, delta);
                const int d = graph_.direction(c, path[static_cast<std::size_t>(t) + 1]);
                if (d >= 0)
                    bump(c, t, d, delta);
            }
            holdFrom_[static_cast<std::size_t>(path.back())] = delta > 0 ? last : kNoHold;
            if (static_cast<int>(lengthCount_.size()) <= last)
                lengthCount_.resize(static_cast<std::size_t>(last) + 1, 0);
            lengthCount_[static_cast<std::size_t>(last)] += delta;
        }

        void ConflictTable::add(const CellPath &path)
        {
            update(path, +1);
        }

        void ConflictTable::remove(const CellPath &path)
        {
            update(path, -1);
        }

        int ConflictTable::visitsAfter(int cell, int t) const
        {
            const std::vector<Entry> &list = entries_[static_cast<std::size_t>(cell)];
            auto it =
                std::upper_bound(list.begin(), list.end(), t, [](int step, const Entry &e) { return step < e.t; });
            int n = 0;
            for (; it != list.end(); ++it)
                if (it->what == kStand)
                    n += it->count;
            return n;
        }

        int ConflictTable::horizon() const
        {
            for (int k = static_cast<int>(lengthCount_.size()) - 1; k >= 0; --k)
                if (lengthCount_[static_cast<std::size_t>(k)] > 0)
                    return k + 1;
            return 0;
        }
    }  // namespace planners
}  // namespace fleet
