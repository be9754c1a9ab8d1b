/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SPACES_GRIDGOALS_
#define FLEET_PLANNERS_SPACES_GRIDGOALS_

#include <optional>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalRegion.h>

#include "core/Grid.h"

namespace fleet
{
    namespace planners
    {
        namespace ob = ompl::base;

        /** \brief Goal of one agent on a GridStateSpace or SpaceTimeStateSpace: being on \e cell, at any time.
            The distance to the goal is the Manhattan distance. */
        class CellGoal : public ob::GoalRegion
        {
        public:
            CellGoal(const ob::SpaceInformationPtr &si, const Cell &cell);
            double distanceGoal(const ob::State *state) const override;
            const Cell &cell() const
            {
                return cell_;
            }

        private:
            Cell cell_;
        };

        /** \brief Goal of K agents on a JointGridStateSpace: every agent i on cells[i], at any time. The
            distance is the sum of the agents' Manhattan distances. */
        class JointGoal : public ob::GoalRegion
        {
        public:
            JointGoal(const ob::SpaceInformationPtr &si, std::vector<Cell> cells);
            double distanceGoal(const ob::State *state) const override;
            const std::vector<Cell> &cells() const
            {
                return cells_;
            }

        private:
            std::vector<Cell> cells_;
        };

        /** \brief The goal cells of \e pdef on a fleet grid space: from a CellGoal, a JointGoal, or an
            ob::GoalState (whose time is ignored). nullopt for any other goal type. */
        std::optional<std::vector<Cell>> goalCells(const ob::ProblemDefinition &pdef);

        /** \brief The cells of one state of a fleet grid space (one cell, or K for the joint space). */
        std::vector<Cell> stateCells(const ob::StateSpace &space, const ob::State *state);
    }  // namespace planners
}  // namespace fleet

#endif
