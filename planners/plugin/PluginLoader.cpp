/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/plugin/PluginLoader.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>

#include "core/Error.h"
#include "planners/registry/PlannerRegistry.h"

namespace fleet
{
    namespace planners
    {
        std::vector<std::string> loadPlannerPlugin(const std::string &path)
        {
            static std::mutex mutex;
            static std::map<std::string, std::vector<std::string>> loaded;  // canonical path -> names
            std::lock_guard<std::mutex> lock(mutex);
            struct stat info;
            if (path.empty() || ::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
                throw InputError("--plugin", "'" + path + "': no such file");
            std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr), &std::free);
            const std::string canonical = real ? real.get() : path;
            auto done = loaded.find(canonical);
            if (done != loaded.end())
                return done->second;
            auto &registry = PlannerRegistry::instance();
            const auto before = registry.names();
            // RTLD_GLOBAL so that the plugin's own dependencies resolve against what the host already has.
            void *handle = ::dlopen(canonical.c_str(), RTLD_NOW | RTLD_GLOBAL);
            if (handle == nullptr)
            {
                const char *why = ::dlerror();
                throw InputError("--plugin", "'" + path + "': cannot load: " + (why ? why : "unknown error"));
            }
            const auto after = registry.names();
            std::vector<std::string> added;
            std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(added));
            if (added.empty())
            {
                ::dlclose(handle);
                throw InputError("--plugin", "'" + path +
                                                 "' registered no planner (a plugin registers with "
                                                 "FLEET_REGISTER_PLANNER at file scope; names must be new)");
            }
            loaded[canonical] = added;
            return added;
        }
    }  // namespace planners
}  // namespace fleet
