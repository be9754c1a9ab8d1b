#ifndef FLEET_BENCH_REPORT_REGIONOVERLAY_
#define FLEET_BENCH_REPORT_REGIONOVERLAY_

#include <vector>

#include "bench/report/Figure.h"
#include "planners/regions/RegionGraph.h"

namespace fleet
{
    /** \brief A figure layer with the topometric region graph: regions tinted (aisles, junctions and open tiles
        told apart by hue), region borders, and the graph's edges between representative cells; and, per robot in
        its colour, the region paths its plans followed (\e regionPaths[i]: region ids in order, one list per
        plan), drawn as wide translucent bands through the regions' representative cells. */
    FigureOverlay regionGraphOverlay(const planners::RegionGraph &graph,
                                     std::vector<std::vector<std::vector<int>>> regionPaths = {});
}  // namespace fleet

#endif
