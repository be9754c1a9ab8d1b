#ifndef FLEET_CORE_TASK_
#define FLEET_CORE_TASK_

#include <string>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    /** \brief A service task T_j = (p_j, r_j, d_j, Delta_j, u_j) of eq. (13), plus the probability that an
        attempt which starts and finishes inside the window succeeds. Times in seconds from the episode start;
        the location is a free cell of the planning grid (its centre is p_j, eq. 3). */
    struct Task
    {
        int id{0};
        Cell cell;
        double release{0.0};   ///< r_j: service cannot start earlier
        double deadline{0.0};  ///< d_j: service must finish by then
        double duration{0.0};  ///< Delta_j > 0: time spent at the location
        double utility{0.0};   ///< u_j > 0
        double success{1.0};   ///< p_j in [0, 1]
    };
}  // namespace fleet

#endif
