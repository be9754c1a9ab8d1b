/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/PathConflicts.h"

#include <algorithm>

namespace fleet
{
    namespace planners
    {
        int appendConflicts(int a, const CellPath &pa, int b, const CellPath &pb, std::vector<PathConflict> &out,
                            int limit, int window)
        {
            int horizon = static_cast<int>(std::max(pa.size(), pb.size()));
            if (window >= 0)
                horizon = std::min(horizon, window + 1);
            int n = 0;
            for (int t = 0; t < horizon && n < limit; ++t)
            {
                const int ua = cellAt(pa, t);
                const int ub = cellAt(pb, t);
                if (ua == ub)
                {
                    out.push_back({a, b, PathConflict::Vertex, ua, ua, t});
                    ++n;
                    continue;
                }
                if (t + 1 < horizon)
                {
                    const int va = cellAt(pa, t + 1);
                    const int vb = cellAt(pb, t + 1);
                    if (va == ub && vb == ua)
                    {
                        out.push_back({a, b, PathConflict::Edge, ua, va, t});
                        ++n;
                    }
                }
            }
            return n;
        }
    }  // namespace planners
}  // namespace fleet
