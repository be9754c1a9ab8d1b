/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PMCBS_PMCBS_
#define FLEET_PLANNERS_PMCBS_PMCBS_

#include <atomic>
#include <memory>
#include <vector>

#include "planners/PlannerIncludes.h"
#include "planners/pmcbs/PmcbsSolver.h"
#include "planners/pmcbs/RegionTimeStateSpace.h"

namespace fleet
{
    namespace planners
    {
        /**
           @anchor PMCBS
           @par Short description
           PM-CBS, the region-level conflict-based search of the paper (§III-C/D/E) as an OMPL planner on a
           JointGridStateSpace (one MAPF instance): it segments the grid into a RegionGraph, runs solvePmcbs with
           goals held forever (the MAPF convention), and returns the refined cells as one joint state per step. The
           per-robot region plans are kept as paths over a RegionTimeStateSpace (getRegionPaths()).
           With \c cell_exact = 1 (the default) every cell is a region of capacity 1 with margin 1, so plans are
           free of vertex and swap conflicts and pass the MAPF validator (following is not used). With
           \c cell_exact = 0 the topometric graph is used: plans are region-time conflict-free, but two robots may
           share an open region cell-wise, which the MAPF validator rejects.
           Suboptimal; incomplete with interval constraints.
           @par External documentation
           The paper in /work/shared/paper.md, §III-C to §III-E; G. Sharon et al., Conflict-based search for
           optimal multi-agent pathfinding, AIJ 219 (2015), DOI 10.1016/j.artint.2014.11.006; M. Phillips,
           M. Likhachev, SIPP, ICRA 2011, DOI 10.1109/ICRA.2011.5980306.
        */
        class PMCBS : public ob::Planner
        {
        public:
            explicit PMCBS(const ob::SpaceInformationPtr &si);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;
            void getPlannerData(ob::PlannerData &data) const override;

            void setCellExact(bool v)
            {
                cellExact_ = v;
            }
            bool getCellExact() const
            {
                return cellExact_;
            }
            void setTileSize(int v);
            int getTileSize() const
            {
                return regionOptions_.tileSize;
            }
            void setMaxAisleCells(int v);
            int getMaxAisleCells() const
            {
                return regionOptions_.maxAisleCells;
            }
            void setCellsPerRobot(int v);
            int getCellsPerRobot() const
            {
                return regionOptions_.cellsPerRobot;
            }
            /** \brief Topometric graph (cell_exact = 0): size the open-region capacities for the fleet being planned
                (RegionGraphOptions::fleetSize). */
            void setFleetSized(bool v)
            {
                fleetSized_ = v;
            }
            bool getFleetSized() const
            {
                return fleetSized_;
            }
            void setMargin(int v);
            int getMargin() const
            {
                return options_.margin;
            }
            void setFocalWeight(double w);
            double getFocalWeight() const
            {
                return options_.focalWeight;
            }
            void setIntervalConstraints(bool v)
            {
                options_.intervalConstraints = v;
            }
            bool getIntervalConstraints() const
            {
                return options_.intervalConstraints;
            }
            void setAvoidOthers(bool v)
            {
                options_.avoidOthers = v;
            }
            bool getAvoidOthers() const
            {
                return options_.avoidOthers;
            }

            /** \brief The last solve's full result (region stays, cells, entry order, counters). */
            const PmcbsResult &getLastResult() const
            {
                return last_;
            }
            /** \brief The last solve's region plans, one path per robot over the region-time space. */
            const std::vector<og::PathGeometricPtr> &getRegionPaths() const
            {
                return regionPaths_;
            }

        private:
            bool cellExact_{true};
            bool fleetSized_{true};
            RegionGraphOptions regionOptions_;
            PmcbsOptions options_;
            PmcbsResult last_;
            std::vector<og::PathGeometricPtr> regionPaths_;
            std::atomic<long> highExpanded_{0};
            std::atomic<long> lowExpanded_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
