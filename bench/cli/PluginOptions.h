#ifndef FLEET_BENCH_CLI_PLUGINOPTIONS_
#define FLEET_BENCH_CLI_PLUGINOPTIONS_

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace fleet
{
    namespace cli
    {
        /** \brief `--plugin LIB.so` (repeatable), shared by every command that takes a planner or an allocator:
            the libraries are loaded, and register their components, before any name is looked up. */
        struct PluginOptions
        {
            std::vector<std::string> paths;

            void add(CLI::App &app);
            /** \brief Loads every library; throws InputError("--plugin", ...) when one cannot be loaded or
                registers nothing. */
            void load() const;
        };

        /** \brief Adds a hidden \e name option that fails with InputError(name, "...; " + instead) when used: for
            options replaced by the NAME:key=value syntax. */
        void addRemovedOption(CLI::App &app, const std::string &name, const std::string &instead);
    }  // namespace cli
}  // namespace fleet

#endif
