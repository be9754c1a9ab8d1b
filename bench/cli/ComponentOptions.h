#ifndef FLEET_BENCH_CLI_COMPONENTOPTIONS_
#define FLEET_BENCH_CLI_COMPONENTOPTIONS_

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "allocation/policies/Policy.h"
#include "bench/cli/PluginOptions.h"
#include "core/ComponentSpec.h"

namespace fleet
{
    namespace cli
    {
        /** \brief `--allocator SPEC` and `--planner SPEC` of `fleet run` and `fleet bench`: the components of a
            coordinated policy, each `NAME` or `NAME:key=value,...`. */
        struct PolicyComponentOptions
        {
            std::string allocator;
            std::string planner;

            void add(CLI::App &app);
            /** \brief True when either option was given. */
            bool given() const
            {
                return !allocator.empty() || !planner.empty();
            }
            /** \brief The parsed specs (empty where not given); throws InputError naming the option for bad
                syntax. */
            PolicyOptions parse() const;
        };

        /** \brief parseComponentSpec() of every item (an option given several times). */
        std::vector<ComponentSpec> parseComponentSpecs(const std::vector<std::string> &items, const std::string &field);
    }  // namespace cli
}  // namespace fleet

#endif
