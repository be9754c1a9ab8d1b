/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PLUGIN_PLUGINLOADER_
#define FLEET_PLANNERS_PLUGIN_PLUGINLOADER_

#include <string>
#include <vector>

namespace fleet
{
    namespace planners
    {
        /** \brief Loads a planner plugin: a shared library whose static initialiser registers one or more planners
            with PlannerRegistry::instance() (FLEET_REGISTER_PLANNER). The library stays loaded for the rest of the
            process. Returns the names it registered. Loading the same path again is a no-op that returns the
            names of the first load. Throws InputError("--plugin", ...) when the file is missing, dlopen fails
            (the message includes dlerror()), or the library registers no planner. */
        std::vector<std::string> loadPlannerPlugin(const std::string &path);
    }  // namespace planners
}  // namespace fleet

#endif
