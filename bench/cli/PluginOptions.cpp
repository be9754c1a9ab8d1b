#include "bench/cli/PluginOptions.h"

#include "core/Error.h"
#include "planners/plugin/PluginLoader.h"

namespace fleet
{
    namespace cli
    {
        void PluginOptions::add(CLI::App &app)
        {
            app.add_option("--plugin", paths, "load a shared library that registers planners first (repeatable)")
                ->allow_extra_args(false);
        }

        void PluginOptions::load() const
        {
            for (const std::string &path : paths)
                planners::loadPlannerPlugin(path);
        }

        void addRemovedOption(CLI::App &app, const std::string &name, const std::string &instead)
        {
            app.add_option_function<std::vector<std::string>>(
                   name,
                   [name, instead](const std::vector<std::string> &)
                   { throw InputError(name, "no longer exists; " + instead); },
                   "")
                ->group("");
        }
    }  // namespace cli
}  // namespace fleet
