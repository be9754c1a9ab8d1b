/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/spaces/GridStateSpace.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            const GridStateSpace::StateType *asGrid(const ob::State *s)
            {
                return s->as<GridStateSpace::StateType>();
            }
            GridStateSpace::StateType *asGrid(ob::State *s)
            {
                return s->as<GridStateSpace::StateType>();
            }
        }  // namespace

        GridStateSpace::GridStateSpace(std::shared_ptr<const OccupancyGrid> grid) : grid_(std::move(grid))
        {
            setName("Grid" + getName());
        }

        bool GridStateSpace::isDiscrete() const
        {
            return true;
        }

        unsigned int GridStateSpace::getDimension() const
        {
            return 2;
        }

        double GridStateSpace::getMaximumExtent() const
        {
            return std::max(0, grid_->width() - 1) + std::max(0, grid_->height() - 1);
        }

        double GridStateSpace::getMeasure() const
        {
            return grid_->cellCount();
        }

        void GridStateSpace::enforceBounds(ob::State *state) const
        {
            auto *s = asGrid(state);
            s->x = std::min(std::max(s->x, 0), grid_->width() - 1);
            s->y = std::min(std::max(s->y, 0), grid_->height() - 1);
        }

        bool GridStateSpace::satisfiesBounds(const ob::State *state) const
        {
            return grid_->inBounds(asGrid(state)->x, asGrid(state)->y);
        }

        void GridStateSpace::copyState(ob::State *destination, const ob::State *source) const
        {
            asGrid(destination)->x = asGrid(source)->x;
            asGrid(destination)->y = asGrid(source)->y;
        }

        double GridStateSpace::distance(const ob::State *state1, const ob::State *state2) const
        {
            return std::abs(asGrid(state1)->x - asGrid(state2)->x) + std::abs(asGrid(state1)->y - asGrid(state2)->y);
        }

        bool GridStateSpace::equalStates(const ob::State *state1, const ob::State *state2) const
        {
            return asGrid(state1)->x == asGrid(state2)->x && asGrid(state1)->y == asGrid(state2)->y;
        }

        void GridStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, ob::State *state) const
        {
            // Rounded linear interpolation: exact at t = 0 and t = 1, a cell in between.
            const auto *a = asGrid(from);
            const auto *b = asGrid(to);
            asGrid(state)->x = static_cast<int>(std::lround(a->x + t * (b->x - a->x)));
            asGrid(state)->y = static_cast<int>(std::lround(a->y + t * (b->y - a->y)));
        }

        unsigned int GridStateSpace::getSerializationLength() const
        {
            return 2 * sizeof(std::int32_t);
        }

        void GridStateSpace::serialize(void *serialization, const ob::State *state) const
        {
            const std::int32_t v[2] = {asGrid(state)->x, asGrid(state)->y};
            std::memcpy(serialization, v, sizeof(v));
        }

        void GridStateSpace::deserialize(ob::State *state, const void *serialization) const
        {
            std::int32_t v[2];
            std::memcpy(v, serialization, sizeof(v));
            asGrid(state)->x = v[0];
            asGrid(state)->y = v[1];
        }

        void GridStateSpace::copyToReals(std::vector<double> &reals, const ob::State *source) const
        {
            reals.assign({static_cast<double>(asGrid(source)->x), static_cast<double>(asGrid(source)->y)});
        }

        void GridStateSpace::copyFromReals(ob::State *destination, const std::vector<double> &reals) const
        {
            asGrid(destination)->x = static_cast<int>(std::lround(reals.at(0)));
            asGrid(destination)->y = static_cast<int>(std::lround(reals.at(1)));
        }

        ob::StateSamplerPtr GridStateSpace::allocDefaultStateSampler() const
        {
            return std::make_shared<GridStateSampler>(this);
        }

        ob::State *GridStateSpace::allocState() const
        {
            return new StateType();
        }

        void GridStateSpace::freeState(ob::State *state) const
        {
            delete asGrid(state);
        }

        void GridStateSpace::printState(const ob::State *state, std::ostream &out) const
        {
            out << "Cell (" << asGrid(state)->x << ", " << asGrid(state)->y << ")\n";
        }

        void GridStateSpace::sanityChecks() const
        {
            ob::StateSpace::sanityChecks(1e-10, 1e-5, ~ob::StateSpace::STATESPACE_INTERPOLATION);
        }

        GridStateSampler::GridStateSampler(const ob::StateSpace *space) : ob::StateSampler(space)
        {
        }

        void GridStateSampler::sampleUniform(ob::State *state)
        {
            const auto &grid = space_->as<GridStateSpace>()->grid();
            asGrid(state)->x = rng_.uniformInt(0, grid.width() - 1);
            asGrid(state)->y = rng_.uniformInt(0, grid.height() - 1);
        }

        void GridStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
        {
            const int r = std::max(0, static_cast<int>(std::floor(distance)));
            asGrid(state)->x = asGrid(near)->x + rng_.uniformInt(-r, r);
            asGrid(state)->y = asGrid(near)->y + rng_.uniformInt(-r, r);
            space_->enforceBounds(state);
        }

        void GridStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
        {
            asGrid(state)->x = static_cast<int>(std::lround(rng_.gaussian(asGrid(mean)->x, stdDev)));
            asGrid(state)->y = static_cast<int>(std::lround(rng_.gaussian(asGrid(mean)->y, stdDev)));
            space_->enforceBounds(state);
        }
    }  // namespace planners
}  // namespace fleet
