/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PMCBS_REGIONREFINEMENT_
#define FLEET_PLANNERS_PMCBS_REGIONREFINEMENT_

#include <vector>

#include "core/Grid.h"
#include "planners/pmcbs/RegionTimeTypes.h"
#include "planners/regions/RegionGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A cell at a time step. */
        struct TimedCell
        {
            Cell cell;
            int t{0};
        };

        /** \brief Grid refinement of paper §III-E: the shortest 4-connected cell path from \e start to \e goal that
            passes through the regions of \e visits in order (a breadth-first search over (cell, visit index), i.e.
            A* with a zero heuristic on unit costs), timed so that the robot enters each region exactly at the
            visit's tIn: it waits on the last cell of a region until its next region's entry time, and it waits on
            its start cell until \e earliestStart. Returns one entry per step, from visits.front().tIn to the arrival
            on the goal cell. Throws RuntimeFailure if the region plan leaves too little time for the cells (which
            the dwell times of RegionSipp rule out). */
        std::vector<TimedCell> refineRegionPlan(const RegionGraph &graph, const std::vector<RegionVisit> &visits,
                                                const Cell &start, const Cell &goal, int earliestStart);
    }  // namespace planners
}  // namespace fleet

#endif
