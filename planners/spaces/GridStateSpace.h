/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SPACES_GRIDSTATESPACE_
#define FLEET_PLANNERS_SPACES_GRIDSTATESPACE_

#include <memory>

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include "core/Grid.h"

namespace fleet
{
    namespace planners
    {
        namespace ob = ompl::base;

        /** \brief The cells of an OccupancyGrid as a discrete OMPL state space (paper §III-A, eq. 1-3).
            A state is one cell (x = column, y = row from the top); the distance is the Manhattan distance,
            the number of 4-connected moves on an empty grid. Every cell in the grid's bounds is a state, blocked
            or not: whether a cell may be occupied is the validity checker's question (GridValidityChecker).
            Interpolation rounds to a cell, so OMPL's interpolation sanity check is skipped (sanityChecks). */
        class GridStateSpace : public ob::StateSpace
        {
        public:
            class StateType : public ob::State
            {
            public:
                int x{0};
                int y{0};
                Cell cell() const
                {
                    return {x, y};
                }
                void setCell(const Cell &c)
                {
                    x = c.x;
                    y = c.y;
                }
            };

            explicit GridStateSpace(std::shared_ptr<const OccupancyGrid> grid);

            const OccupancyGrid &grid() const
            {
                return *grid_;
            }
            const std::shared_ptr<const OccupancyGrid> &gridPtr() const
            {
                return grid_;
            }

            bool isDiscrete() const override;
            unsigned int getDimension() const override;
            double getMaximumExtent() const override;
            double getMeasure() const override;
            void enforceBounds(ob::State *state) const override;
            bool satisfiesBounds(const ob::State *state) const override;
            void copyState(ob::State *destination, const ob::State *source) const override;
            double distance(const ob::State *state1, const ob::State *state2) const override;
            bool equalStates(const ob::State *state1, const ob::State *state2) const override;
            void interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const override;
            unsigned int getSerializationLength() const override;
            void serialize(void *serialization, const ob::State *state) const override;
            void deserialize(ob::State *state, const void *serialization) const override;
            void copyToReals(std::vector<double> &reals, const ob::State *source) const override;
            void copyFromReals(ob::State *destination, const std::vector<double> &reals) const override;
            ob::StateSamplerPtr allocDefaultStateSampler() const override;
            ob::State *allocState() const override;
            void freeState(ob::State *state) const override;
            void printState(const ob::State *state, std::ostream &out) const override;
            /** \brief OMPL's checks without the interpolation check, which rounding to cells cannot pass. */
            void sanityChecks() const override;

        private:
            std::shared_ptr<const OccupancyGrid> grid_;
        };

        /** \brief Uniform sampling over the cells of the grid's bounds (blocked cells included). */
        class GridStateSampler : public ob::StateSampler
        {
        public:
            explicit GridStateSampler(const ob::StateSpace *space);
            void sampleUniform(ob::State *state) override;
            void sampleUniformNear(ob::State *state, const ob::State *near, double distance) override;
            void sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) override;
        };
    }  // namespace planners
}  // namespace fleet

#endif
