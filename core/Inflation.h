#ifndef FLEET_CORE_INFLATION_
#define FLEET_CORE_INFLATION_

#include "core/Grid.h"

namespace fleet
{
    /** \brief The planning grid G~ = inflate(G, r) of eq. (2): a cell is blocked when the disc of radius \e r (in
        cells) at its centre reaches some obstacle cell's unit square, i.e. when
        hypot(max(0, |dx| - 1/2), max(0, |dy| - 1/2)) <= r for the offset (dx, dy) between the two cells. A robot
        of that radius at the centre of a free cell of G~ then touches no obstacle of G, whatever the radius (a 4-cell
        radius on a 0.05 m map); r < 1/2 leaves G unchanged, as eq. (2)'s centre-to-centre distance does for the
        paper's r = 0.4. The map edge is not inflated: maps whose edge is a wall draw it as obstacle cells. */
    OccupancyGrid inflate(const OccupancyGrid &grid, double radius);
}  // namespace fleet

#endif
