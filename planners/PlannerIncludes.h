/* fleet: warehouse fleet allocation, planning and simulation. */
/* The OMPL headers every fleet planner needs, and the namespace aliases they use. */

#ifndef FLEET_PLANNERS_PLANNERINCLUDES_
#define FLEET_PLANNERS_PLANNERINCLUDES_

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

namespace fleet
{
    namespace planners
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
    }  // namespace planners
}  // namespace fleet

#endif
