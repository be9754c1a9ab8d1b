/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_SPACES_SPACETIMESTATESPACE_
#define FLEET_PLANNERS_SPACES_SPACETIMESTATESPACE_

#include <memory>

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/DiscreteStateSpace.h>

#include "planners/spaces/GridStateSpace.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A grid cell and a discrete time step t in [0, horizon]: the search space of space-time A*,
            the low level of CBS (Sharon et al. 2015). Component 0 is a GridStateSpace, component 1 a
            DiscreteStateSpace for t; both have weight 1, so the distance is Manhattan distance plus |dt|. */
        class SpaceTimeStateSpace : public ob::CompoundStateSpace
        {
        public:
            class StateType : public ob::CompoundState
            {
            public:
                Cell cell() const
                {
                    return as<GridStateSpace::StateType>(0)->cell();
                }
                void setCell(const Cell &c)
                {
                    as<GridStateSpace::StateType>(0)->setCell(c);
                }
                int time() const
                {
                    return as<ob::DiscreteStateSpace::StateType>(1)->value;
                }
                void setTime(int t)
                {
                    as<ob::DiscreteStateSpace::StateType>(1)->value = t;
                }
            };

            SpaceTimeStateSpace(std::shared_ptr<const OccupancyGrid> grid, int horizon);

            const OccupancyGrid &grid() const
            {
                return gridSpace_->grid();
            }
            int horizon() const
            {
                return horizon_;
            }

            ob::State *allocState() const override;
            void copyToReals(std::vector<double> &reals, const ob::State *source) const override;
            void copyFromReals(ob::State *destination, const std::vector<double> &reals) const override;
            /** \brief OMPL's checks without the interpolation check, which rounding to cells cannot pass. */
            void sanityChecks() const override;

        private:
            std::shared_ptr<GridStateSpace> gridSpace_;
            int horizon_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
