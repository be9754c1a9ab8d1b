#ifndef FLEET_CORE_INFLATION_
#define FLEET_CORE_INFLATION_

#include "core/Grid.h"

namespace fleet
{
    /** \brief The planning grid G~ = inflate(G, r) of eq. (2): a cell is blocked when the Euclidean distance
        between its centre and the centre of some obstacle cell is at most \e radius (in cells), i.e. the
        morphological dilation of G by a disc of that radius. r < 1 leaves G unchanged. The map edge is not
        inflated: maps whose edge is a wall draw it as obstacle cells. */
    OccupancyGrid inflate(const OccupancyGrid &grid, double radius);
}  // namespace fleet

#endif
