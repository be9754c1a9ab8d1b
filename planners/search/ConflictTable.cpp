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
            , holdFrom_(static_cast<std::size_t>(graph.cellCount()), kNoHold)
            , visits_(static_cast<std::size_t>(graph.cellCount()), 0)
        {
        }

        ConflictTable::Block &ConflictTable::blockFor(int cell, int t)
        {
            const auto row = static_cast<std::size_t>(t);
            if (row >= rows_.size())
                rows_.resize(row + 1);
            if (rows_[row].empty())
                rows_[row].assign((static_cast<std::size_t>(graph_.cellCount()) >> kBlockBits) + 1, -1);
            int &b = rows_[row][static_cast<std::size_t>(cell) >> kBlockBits];
            if (b < 0)
            {
                b = static_cast<int>(blocks_.size());
                blocks_.emplace_back();
                std::fill(std::begin(blocks_.back().stand), std::end(blocks_.back().stand), std::uint16_t(0));
                std::fill(std::begin(blocks_.back().move), std::end(blocks_.back().move), std::uint16_t(0));
            }
            return blocks_[static_cast<std::size_t>(b)];
        }

        void ConflictTable::update(const CellPath &path, int delta)
        {
            if (path.empty())
                return;
            const int last = static_cast<int>(path.size()) - 1;  // arrival step: held from here on
            for (int t = 0; t < last; ++t)
            {
                const int c = path[static_cast<std::size_t>(t)];
                Block &b = blockFor(c, t);
                const std::size_t i = static_cast<std::size_t>(c) & kMask;
                b.stand[i] = static_cast<std::uint16_t>(b.stand[i] + delta);
                visits_[static_cast<std::size_t>(c)] += delta;
                const int d = graph_.direction(c, path[static_cast<std::size_t>(t) + 1]);
                if (d >= 0)
                {
                    std::uint16_t &m = b.move[4 * i + static_cast<std::size_t>(d)];
                    m = static_cast<std::uint16_t>(m + delta);
                }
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
            if (visits_[static_cast<std::size_t>(cell)] == 0)
                return 0;
            int n = 0;
            for (int k = t + 1; k < static_cast<int>(rows_.size()); ++k)
            {
                const Block *b = blockAt(cell, k);
                if (b != nullptr)
                    n += b->stand[static_cast<std::size_t>(cell) & kMask];
            }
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
