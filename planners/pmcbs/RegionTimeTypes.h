/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PMCBS_REGIONTIMETYPES_
#define FLEET_PLANNERS_PMCBS_REGIONTIMETYPES_

#include <climits>
#include <vector>

namespace fleet
{
    namespace planners
    {
        /** \brief Time steps are integers (one move per step); kForever stands for "never ends". */
        constexpr int kForever = INT_MAX / 4;

        /** \brief A half-open time interval [from, to). */
        struct TimeInterval
        {
            int from{0};
            int to{0};
        };

        /** \brief One stay of a robot in a region (paper §III-D): it is inside during [tIn, tOut). For conflicts
            the stay is extended by the planner's margin, [tIn, tOut + margin), so that a robot may enter a region
            only some steps after another has left it (a margin of 1 rules out two robots swapping across a
            region boundary). \e start marks the stay in which the robot begins. */
        struct RegionVisit
        {
            int region{-1};
            int tIn{0};
            int tOut{0};
            bool start{false};
        };

        /** \brief A CBS constraint of §III-D: the robot's (margin-extended) stay in \e region must not overlap
            \e during. */
        struct RegionConstraint
        {
            int region{-1};
            TimeInterval during;
        };

        /** \brief A region-time conflict: during [from, to) region \e region holds more robots than allowed. Robots
            that start in the same region may share it beyond its capacity until they leave (they are there
            already); any other robot entering it then, or beyond capacity, is a conflict. \e robots are the ones
            present at \e from. */
        struct RegionConflict
        {
            int region{-1};
            int from{0};
            int to{0};
            std::vector<int> robots;
        };
    }  // namespace planners
}  // namespace fleet

#endif
