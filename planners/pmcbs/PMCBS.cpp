/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/pmcbs/PMCBS.h"

#include <ompl/base/PlannerData.h>

#include "core/Error.h"
#include "planners/prioritized/JointSolution.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/spaces/GridGoals.h"

namespace fleet
{
    namespace planners
    {
        PMCBS::PMCBS(const ob::SpaceInformationPtr &si) : ob::Planner(si, "PMCBS")
        {
            specs_.recognizedGoal = ob::GOAL_REGION;
            specs_.directed = true;
            options_.timeLimit = 0.0;  // the termination condition decides
            options_.holdGoalForever = true;
            declareParam<bool>("cell_exact", this, &PMCBS::setCellExact, &PMCBS::getCellExact, "0,1");
            declareParam<int>("tile_size", this, &PMCBS::setTileSize, &PMCBS::getTileSize, "1:1:16");
            declareParam<int>("max_aisle_cells", this, &PMCBS::setMaxAisleCells, &PMCBS::getMaxAisleCells, "1:1:64");
            declareParam<int>("cells_per_robot", this, &PMCBS::setCellsPerRobot, &PMCBS::getCellsPerRobot, "1:1:16");
            declareParam<bool>("fleet_sized", this, &PMCBS::setFleetSized, &PMCBS::getFleetSized, "0,1");
            declareParam<int>("margin", this, &PMCBS::setMargin, &PMCBS::getMargin, "0:1:4");
            declareParam<double>("focal_weight", this, &PMCBS::setFocalWeight, &PMCBS::getFocalWeight, "1.:0.1:10.");
            declareParam<bool>("interval_constraints", this, &PMCBS::setIntervalConstraints,
                               &PMCBS::getIntervalConstraints, "0,1");
            declareParam<bool>("avoid_others", this, &PMCBS::setAvoidOthers, &PMCBS::getAvoidOthers, "0,1");
            addPlannerProgressProperty("high level expanded INTEGER",
                                       [this] { return std::to_string(highExpanded_.load()); });
            addPlannerProgressProperty("low level expanded INTEGER",
                                       [this] { return std::to_string(lowExpanded_.load()); });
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
        void PMCBS::setFocalWeight(double w)
        {
            if (!(w >= 1.0))
                throw ompl::Exception(getName(), "focal_weight must be >= 1");
            options_.focalWeight = w;
        }

        void PMCBS::clear()
        {
            ob::Planner::clear();
            last_ = PmcbsResult();
            regionPaths_.clear();
            highExpanded_ = 0;
            lowExpanded_ = 0;
        }

        void PMCBS::getPlannerData(ob::PlannerData &data) const
        {
            ob::Planner::getPlannerData(data);
            data.properties["high level expanded INTEGER"] = std::to_string(highExpanded_.load());
            data.properties["low level expanded INTEGER"] = std::to_string(lowExpanded_.load());
        }

        ob::PlannerStatus PMCBS::solve(const ob::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            const JointGridStateSpace &space = jointSpaceOf(si_, getName());
            const ob::State *start = pis_.nextStart();
            if (start == nullptr)
                return ob::PlannerStatus::INVALID_START;
            const auto goals = goalCells(*pdef_);
            const std::vector<Cell> starts = space.cells(start);
            if (!goals || goals->size() != starts.size())
                return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            RegionGraphOptions ro = regionOptions_;
            if (fleetSized_)
                ro.fleetSize = static_cast<int>(starts.size());
            if (cellExact_)
                ro = RegionGraphOptions{1, 1, 0, 1};  // every cell its own region of capacity 1
            auto graph = std::make_shared<const RegionGraph>(space.grid(), ro);
            std::vector<PmcbsRobot> robots(starts.size());
            for (std::size_t i = 0; i < robots.size(); ++i)
            {
                robots[i].start = starts[i];
                robots[i].goal = (*goals)[i];
            }
            PmcbsOptions opt = options_;
            if (cellExact_)
                opt.margin = std::max(1, opt.margin);  // a margin of 1 is what rules out swaps between cells
            try
            {
                last_ = solvePmcbs(*graph, robots, opt, [&ptc] { return ptc.eval(); });
            }
            catch (const InputError &e)
            {
                OMPL_INFORM("%s: %s", getName().c_str(), e.what());
                return ob::PlannerStatus::INVALID_START;
            }
            highExpanded_ = static_cast<long>(last_.highLevelExpanded);
            lowExpanded_ = static_cast<long>(last_.lowLevelExpanded);
            switch (last_.status)
            {
                case PmcbsStatus::Timeout:
                    return ob::PlannerStatus::TIMEOUT;
                case PmcbsStatus::Unsolvable:
                    OMPL_INFORM("%s: %s", getName().c_str(), last_.message.c_str());
                    return ob::PlannerStatus::INVALID_GOAL;
                case PmcbsStatus::Exhausted:
                    OMPL_INFORM("%s: %s", getName().c_str(), last_.message.c_str());
                    return ob::PlannerStatus::ABORT;
                case PmcbsStatus::OverCapacity:
                    OMPL_INFORM("%s: %s", getName().c_str(), last_.message.c_str());
                    return ob::PlannerStatus::INVALID_START;
                case PmcbsStatus::Solved:
                    break;
            }
            std::vector<std::vector<Cell>> paths(robots.size());
            auto regionSi = std::make_shared<ob::SpaceInformation>(
                std::make_shared<RegionTimeStateSpace>(graph, std::max(1, last_.makespan + 1)));
            regionSi->setStateValidityChecker([](const ob::State *) { return true; });
            regionSi->setMotionValidator(std::make_shared<RegionTimeMotionValidator>(regionSi));
            regionSi->setup();
            ob::State *rs = regionSi->allocState();
            for (std::size_t i = 0; i < robots.size(); ++i)
            {
                for (const auto &c : last_.plans[i].cells)
                    paths[i].push_back(c.cell);
                auto rp = std::make_shared<og::PathGeometric>(regionSi);
                for (const auto &v : last_.plans[i].regions)
                {
                    rs->as<RegionTimeStateSpace::StateType>()->set(v.region, v.tIn);
                    rp->append(rs);
                }
                regionPaths_.push_back(rp);
            }
            regionSi->freeState(rs);
            addJointSolution(si_, pdef_, paths, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(PMCBS, (fleet::planners::PlannerInfo{
                                  "PMCBS",
                                  "region-level CBS of the paper with a safe-interval low level; suboptimal, "
                                  "incomplete (cell_exact=1: MAPF-valid plans)",
                                  fleet::planners::PlannerSpace::Joint, false,
                                  [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr {
                                      return std::make_shared<fleet::planners::PMCBS>(si);
                                  }}));
