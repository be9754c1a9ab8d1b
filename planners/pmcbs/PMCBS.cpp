/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/pmcbs/PMCBS.h"

#include <algorithm>
#include <map>

#include <ompl/base/PlannerData.h>

#include "core/Error.h"
#include "planners/mapf/JointSolution.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/spaces/GridGoals.h"

namespace fleet
{
    namespace planners
    {
        PMCBS::PMCBS(const ob::SpaceInformationPtr &si) : JointPlanner(si, "PMCBS")
        {
            options_.timeLimit = 0.0;  // the termination condition decides
            options_.holdGoalForever = true;
            declareParam<bool>("cell_exact", this, &PMCBS::setCellExact, &PMCBS::getCellExact, "0,1");
            declareParam<int>("tile_size", this, &PMCBS::setTileSize, &PMCBS::getTileSize, "1:1:16");
            declareParam<int>("max_aisle_cells", this, &PMCBS::setMaxAisleCells, &PMCBS::getMaxAisleCells, "1:1:64");
            declareParam<int>("cells_per_robot", this, &PMCBS::setCellsPerRobot, &PMCBS::getCellsPerRobot, "1:1:16");
            declareParam<bool>("fleet_sized", this, &PMCBS::setFleetSized, &PMCBS::getFleetSized, "0,1");
            declareParam<int>("margin", this, &PMCBS::setMargin, &PMCBS::getMargin, "0:1:4");
            declareParam<double>("w", this, &PMCBS::setW, &PMCBS::getW, "1.:0.1:10.");
            declareParam<bool>("interval_constraints", this, &PMCBS::setIntervalConstraints,
                               &PMCBS::getIntervalConstraints, "0,1");
            declareParam<bool>("avoid_others", this, &PMCBS::setAvoidOthers, &PMCBS::getAvoidOthers, "0,1");
            addPlannerProgressProperty("cells repaired INTEGER",
                                       [this] { return std::to_string(cellsRepaired_.load()); });
        }

        void PMCBS::setTileSize(int v)
        {
            if (v < 1)
                throw ompl::Exception(getName(), "tile_size must be >= 1");
            regionOptions_.tileSize = v;
        }
        void PMCBS::setMaxAisleCells(int v)
        {
            if (v < 1)
                throw ompl::Exception(getName(), "max_aisle_cells must be >= 1");
            regionOptions_.maxAisleCells = v;
        }
        void PMCBS::setCellsPerRobot(int v)
        {
            if (v < 1)
                throw ompl::Exception(getName(), "cells_per_robot must be >= 1");
            regionOptions_.cellsPerRobot = v;
        }
        void PMCBS::setMargin(int v)
        {
            if (v < 0)
                throw ompl::Exception(getName(), "margin must be >= 0");
            options_.margin = v;
        }
        void PMCBS::setW(double w)
        {
            if (!(w >= 1.0))
                throw ompl::Exception(getName(), "w must be >= 1");
            options_.focalWeight = w;
        }

        void PMCBS::clear()
        {
            JointPlanner::clear();
            last_ = PmcbsResult();
            repair_ = CorridorRepair();
            graph_.reset();
            regionPaths_.clear();
            cellsRepaired_ = 0;
        }

        void PMCBS::getPlannerData(ob::PlannerData &data) const
        {
            JointPlanner::getPlannerData(data);
            data.properties["cells repaired INTEGER"] = std::to_string(cellsRepaired_.load());
        }

        JointSearchResult PMCBS::solveInstance(const MapfInstance &instance, const std::function<bool()> &stop)
        {
            JointSearchResult out;
            last_ = PmcbsResult();
            repair_ = CorridorRepair();
            regionPaths_.clear();
            cellsRepaired_ = 0;
            const JointGridStateSpace &space = jointSpaceOf(si_, getName());
            const std::size_t n = instance.agentCount();
            if (!schedules_.empty() && schedules_.size() != n)
                throw ompl::Exception(
                    getName(), std::to_string(schedules_.size()) + " schedules for " + std::to_string(n) + " agents");
            RegionGraphOptions ro = regionOptions_;
            if (fleetSized_)
                ro.fleetSize = static_cast<int>(n);
            if (cellExact_)
            {
                ro = RegionGraphOptions{};  // every cell its own region of capacity 1
                ro.tileSize = 1;
                ro.maxAisleCells = 1;
                ro.junctionMaxCells = 0;
                ro.cellsPerRobot = 1;
            }
            std::vector<PmcbsRobot> robots(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                robots[i].start = instance.graph->cell(instance.starts[i]);
                robots[i].goal = instance.graph->cell(instance.goals[i]);
                if (!schedules_.empty())
                {
                    robots[i].earliestStart = schedules_[i].earliestStart;
                    robots[i].service = schedules_[i].service;
                    robots[i].deadline = schedules_[i].deadline;
                    robots[i].utility = schedules_[i].utility;
                }
                // A goal held for good is a region of its own: other robots pass it only before its robot parks.
                if (options_.holdGoalForever && !cellExact_)
                    ro.ownRegionCells.push_back(robots[i].goal);
            }
            if (stop())
            {
                out.outcome = JointSearchResult::Stopped;
                return out;
            }
            auto graph = std::make_shared<const RegionGraph>(space.grid(), ro);
            graph_ = graph;
            if (stop())
            {
                out.outcome = JointSearchResult::Stopped;
                return out;
            }
            PmcbsOptions opt = options_;
            if (cellExact_)
                opt.margin = std::max(1, opt.margin);  // a margin of 1 is what rules out swaps between cells
            try
            {
                last_ = solvePmcbs(*graph, robots, opt, stop);
            }
            catch (const InputError &e)
            {
                last_.status = PmcbsStatus::Unsolvable;
                last_.message = e.what();
                OMPL_INFORM("%s: %s", getName().c_str(), e.what());
                return out;
            }
            highLevelExpanded_ = static_cast<long>(last_.highLevelExpanded);
            lowLevelExpanded_ = static_cast<long>(last_.lowLevelExpanded);
            if (last_.status == PmcbsStatus::Timeout)
            {
                out.outcome = JointSearchResult::Stopped;
                return out;
            }
            if (last_.status != PmcbsStatus::Solved)
            {
                OMPL_INFORM("%s: %s: %s", getName().c_str(), pmcbsStatusName(last_.status), last_.message.c_str());
                return out;
            }
            keepRegionPaths();
            repair_ = repairMeetingCells(*graph, robots, last_.priorityOrder, opt.holdGoalForever, last_.plans, stop);
            cellsRepaired_ = repair_.robotsRefined;
            if (!repair_.ok)
            {
                if (repair_.stopped)
                {
                    out.outcome = JointSearchResult::Stopped;
                    return out;
                }
                OMPL_INFORM("%s: cell refinement: %s", getName().c_str(), repair_.message.c_str());
                return out;
            }
            last_.sumOfArrivals = 0;
            last_.makespan = 0;
            out.paths.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto &plan = last_.plans[i];
                last_.sumOfArrivals += plan.arrival - std::max(robots[i].earliestStart, opt.now);
                last_.makespan = std::max(last_.makespan, plan.arrival);
                for (const auto &c : plan.cells)
                    out.paths[i].push_back(instance.graph->index(c.cell));
            }
            out.outcome = JointSearchResult::Solved;
            return out;
        }

        void PMCBS::keepRegionPaths()
        {
            regionPaths_.clear();
            int horizon = 1;
            for (const auto &plan : last_.plans)
                for (const auto &v : plan.regions)
                    horizon = std::max(horizon, v.tIn + 1);
            auto regionSi =
                std::make_shared<ob::SpaceInformation>(std::make_shared<RegionTimeStateSpace>(graph_, horizon));
            regionSi->setStateValidityChecker([](const ob::State *) { return true; });
            regionSi->setMotionValidator(std::make_shared<RegionTimeMotionValidator>(regionSi));
            regionSi->setup();
            ob::State *rs = regionSi->allocState();
            for (const auto &plan : last_.plans)
            {
                auto rp = std::make_shared<og::PathGeometric>(regionSi);
                for (const auto &v : plan.regions)
                {
                    rs->as<RegionTimeStateSpace::StateType>()->set(v.region, v.tIn);
                    rp->append(rs);
                }
                regionPaths_.push_back(rp);
            }
            regionSi->freeState(rs);
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(PMCBS, (fleet::planners::PlannerInfo{
                                  "PMCBS",
                                  "region-level CBS of the paper on the topometric graph, refined into cells "
                                  "(meetings re-timed in the region corridors); suboptimal, incomplete",
                                  fleet::planners::PlannerSpace::Joint, false,
                                  [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                  { return std::make_shared<fleet::planners::PMCBS>(si); }}));
