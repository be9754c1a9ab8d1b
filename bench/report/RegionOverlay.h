#ifndef FLEET_BENCH_REPORT_REGIONOVERLAY_
#define FLEET_BENCH_REPORT_REGIONOVERLAY_

#include "bench/report/Figure.h"
#include "planners/regions/RegionGraph.h"

namespace fleet
{
    /** \brief A figure layer with the topometric region graph: regions tinted (aisles, junctions and open tiles
        told apart by hue), region borders, and the graph's edges between representative cells. */
    FigureOverlay regionGraphOverlay(const planners::RegionGraph &graph);
}  // namespace fleet

#endif
