/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/SafeIntervalTable.h"

#include <algorithm>
#include <stdexcept>

namespace fleet
{
    namespace planners
    {
        SafeIntervalTable::SafeIntervalTable(int cellCount, int window)
            : window_(window)
            , occupied_(static_cast<std::size_t>(cellCount))
            , heldFrom_(static_cast<std::size_t>(cellCount), SafeInterval::kForever)
            , forbidden_(static_cast<std::size_t>(cellCount))
            , cache_(static_cast<std::size_t>(cellCount))
            , cached_(static_cast<std::size_t>(cellCount), 0)
            , isTouched_(static_cast<std::size_t>(cellCount), 0)
        {
        }

        void SafeIntervalTable::touch(int cell)
        {
            const auto uc = static_cast<std::size_t>(cell);
            cached_[uc] = 0;
            if (isTouched_[uc] == 0)
            {
                isTouched_[uc] = 1;
                touched_.push_back(cell);
            }
        }

        void SafeIntervalTable::clear()
        {
            for (const int cell : touched_)
            {
                const auto uc = static_cast<std::size_t>(cell);
                occupied_[uc].clear();
                forbidden_[uc].clear();
                heldFrom_[uc] = SafeInterval::kForever;
                cached_[uc] = 0;
                isTouched_[uc] = 0;
            }
            touched_.clear();
            size_ = 0;
        }

        void SafeIntervalTable::occupy(int cell, int t, int delta)
        {
            touch(cell);
            auto &v = occupied_[static_cast<std::size_t>(cell)];
            auto it = std::lower_bound(v.begin(), v.end(), std::make_pair(t, 0),
                                       [](const std::pair<int, int> &a, const std::pair<int, int> &b)
                                       { return a.first < b.first; });
            if (it != v.end() && it->first == t)
            {
                it->second += delta;
                if (it->second == 0)
                {
                    v.erase(it);
                    --size_;
                }
                return;
            }
            if (delta < 0)
                throw std::logic_error("SafeIntervalTable: released a step that was not reserved");
            v.insert(it, {t, delta});
            ++size_;
        }

        void SafeIntervalTable::forbid(int from, int to, int t, int delta)
        {
            touch(from);
            auto &v = forbidden_[static_cast<std::size_t>(from)];
            auto it = std::lower_bound(v.begin(), v.end(), Forbidden{t, to, 0},
                                       [](const Forbidden &a, const Forbidden &b)
                                       { return a.t != b.t ? a.t < b.t : a.to < b.to; });
            if (it != v.end() && it->t == t && it->to == to)
            {
                it->count += delta;
                if (it->count == 0)
                {
                    v.erase(it);
                    --size_;
                }
                return;
            }
            if (delta < 0)
                throw std::logic_error("SafeIntervalTable: released a move that was not reserved");
            v.insert(it, {t, to, delta});
            ++size_;
        }

        namespace
        {
            /** Applies \e vertex(cell, t), \e move(from, to, t) and \e hold(cell, t) to what \e path reserves. */
            template <typename Vertex, typename Move, typename Hold>
            void forEachReservation(const CellPath &path, int window, Vertex vertex, Move move, Hold hold)
            {
                if (path.empty())
                    return;
                const int last = static_cast<int>(path.size()) - 1;
                const int end = window < 0 ? last : std::min(last, window + 1);  // steps before \e end
                for (int t = 0; t < end; ++t)
                {
                    const auto ut = static_cast<std::size_t>(t);
                    if (window < 0 || t <= window)
                        vertex(path[ut], t);
                    if (path[ut] != path[ut + 1] && (window < 0 || t + 1 <= window))
                        move(path[ut + 1], path[ut], t);  // the swap of the reserved move
                }
                if (window < 0)
                    hold(path.back(), last);
                else
                    for (int t = last; t <= window; ++t)
                        vertex(path.back(), t);
            }
        }  // namespace

        void SafeIntervalTable::reserve(const CellPath &path)
        {
            forEachReservation(
                path, window_, [this](int c, int t) { occupy(c, t, +1); },
                [this](int from, int to, int t) { forbid(from, to, t, +1); },
                [this](int c, int t)
                {
                    touch(c);
                    int &h = heldFrom_[static_cast<std::size_t>(c)];
                    if (h != SafeInterval::kForever)
                        throw std::logic_error("SafeIntervalTable: two paths hold one goal");
                    h = t;
                    ++size_;
                });
        }

        void SafeIntervalTable::release(const CellPath &path)
        {
            forEachReservation(
                path, window_, [this](int c, int t) { occupy(c, t, -1); },
                [this](int from, int to, int t) { forbid(from, to, t, -1); },
                [this](int c, int t)
                {
                    touch(c);
                    int &h = heldFrom_[static_cast<std::size_t>(c)];
                    if (h != t)
                        throw std::logic_error("SafeIntervalTable: released a goal that was not held");
                    h = SafeInterval::kForever;
                    --size_;
                });
        }

        void SafeIntervalTable::intervals(int cell, std::vector<SafeInterval> &out) const
        {
            out = intervals(cell);
        }

        const std::vector<SafeInterval> &SafeIntervalTable::intervals(int cell) const
        {
            const auto uc = static_cast<std::size_t>(cell);
            std::vector<SafeInterval> &out = cache_[uc];
            if (cached_[uc] != 0)
                return out;
            cached_[uc] = 1;
            out.clear();
            const int held = heldFrom_[static_cast<std::size_t>(cell)];
            int lo = 0;
            for (const auto &o : occupied_[static_cast<std::size_t>(cell)])
            {
                if (o.first >= held)
                    break;
                if (o.first > lo)
                    out.push_back({lo, o.first - 1});
                lo = o.first + 1;
            }
            if (lo < held)
                out.push_back({lo, held == SafeInterval::kForever ? SafeInterval::kForever : held - 1});
            return out;
        }

        bool SafeIntervalTable::moveForbidden(int from, int to, int t) const
        {
            const auto &v = forbidden_[static_cast<std::size_t>(from)];
            const auto it = std::lower_bound(v.begin(), v.end(), Forbidden{t, to, 0},
                                             [](const Forbidden &a, const Forbidden &b)
                                             { return a.t != b.t ? a.t < b.t : a.to < b.to; });
            return it != v.end() && it->t == t && it->to == to;
        }
    }  // namespace planners
}  // namespace fleet
