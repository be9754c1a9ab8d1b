/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PMCBS_REGIONSIPP_
#define FLEET_PLANNERS_PMCBS_REGIONSIPP_

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "planners/pmcbs/RegionOccupancy.h"
#include "planners/pmcbs/RegionTimeTypes.h"
#include "planners/regions/RegionGraph.h"

namespace fleet
{
    namespace planners
    {
        /** \brief The low level of PM-CBS: safe-interval path planning (Phillips and Likhachev, ICRA 2011) on the
            region graph, replacing the constraint-blind Dijkstra of paper §III-D a. A robot stays in region R at
            least dwell(R) = span(R) + 1 steps (enough to cross it from any cell to any cell, so every region-time
            plan can be refined into a cell path, §III-E), may wait longer, and its margin-extended stays must lie
            inside safe intervals. Finds the earliest arrival at the goal region that leaves room for the goal stay.
            The heuristic is the exact dwell-time distance to the goal on the region graph, cached per goal. */
        class RegionSipp
        {
        public:
            struct Query
            {
                int startRegion{-1};
                int goalRegion{-1};
                int presentFrom{0};    ///< the robot is in its start region from this step on
                int earliestStart{0};  ///< it may not leave its start cell before this step
                int service{0};        ///< steps held on the goal cell after arriving
                bool holdForever{false};
            };

            RegionSipp(const RegionGraph &graph, int margin);

            /** \brief Plans one robot; returns false when no plan respects \e reservations. \e expanded grows by
                the number of search states expanded. */
            bool plan(const Query &query, RegionReservations &reservations, std::vector<RegionVisit> &out,
                      std::size_t &expanded);

            int dwell(int region) const
            {
                return graph_.region(region).span + 1;
            }
            /** \brief Steps the goal stay lasts: reach the goal cell from anywhere in the region, then serve. */
            int goalDwell(int region, int service) const
            {
                return graph_.region(region).span + 1 + service;
            }
            /** \brief Lower bound on the steps from entering \e region to entering \e goal. */
            int heuristic(int region, int goal);

        private:
            const std::vector<int> &distancesTo(int goal);

            const RegionGraph &graph_;
            int margin_;
            std::unordered_map<int, std::vector<int>> toGoal_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
