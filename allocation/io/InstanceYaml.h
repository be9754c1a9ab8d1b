#ifndef FLEET_ALLOCATION_IO_INSTANCEYAML_
#define FLEET_ALLOCATION_IO_INSTANCEYAML_

#include <string>

#include <yaml-cpp/yaml.h>

#include "allocation/AllocationProblem.h"

namespace fleet
{
    namespace allocation
    {
        /** \brief Reads an allocation instance (the YAML format of docs/allocation.md: robots, tasks, travel as
            map + speed or explicit matrices, optional uncertainty, failure_duration and success_overrides). Throws
            InputError naming the file, the line and the field on any bad value, unknown key, unknown or duplicate
            id, or matrix of the wrong size. A map path is relative to the instance file. */
        AllocationProblem readInstance(const std::string &path);

        /** \brief The same from text; \e name is used in messages, \e baseDir resolves a relative map path. */
        AllocationProblem parseInstance(const std::string &text, const std::string &name, const std::string &baseDir);

        /** \brief The instance as YAML in the format readInstance() reads (every number written so that it reads
            back bit for bit). Travel: explicit matrices, or, when \e map is given, `map: MAP, speed: SPEED`: the
            caller guarantees that the problem's travel times are that map's (AllocationProblem::fromTravelTimes). */
        std::string writeInstance(const AllocationProblem &problem, const std::string &map = "", double speed = 0.0);

        /** \brief A travel-time model in the format of the instance's `uncertainty` section: `{model:
            deterministic}` or `{model: discrete, outcomes: [{probability, scale}, ...]}`. Errors are InputError
            naming \e file, the node's line and \e field. */
        TravelModel readTravelModel(const YAML::Node &node, const std::string &file, const std::string &field);
    }  // namespace allocation
}  // namespace fleet

#endif
