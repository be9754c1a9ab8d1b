#ifndef FLEET_BENCH_CLI_SCENARIOOPTIONS_
#define FLEET_BENCH_CLI_SCENARIOOPTIONS_

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/Localizer.h"
#include "core/Scenario.h"
#include "core/World.h"

namespace fleet
{
    namespace cli
    {
        /** \brief The scenario options `fleet run` and `fleet bench` share: an optional scenario file (the
            embedded default otherwise) and overrides of its map, robot and task counts and step limit. */
        struct ScenarioOptions
        {
            std::string scenario;
            std::string map;
            int robots{0};
            /** \brief Set before add(): `--robots` takes a comma-separated list into \e robotCounts (`fleet bench`
                runs one campaign per count, setting \e robots to each before load()). */
            bool robotList{false};
            std::vector<int> robotCounts;
            int tasks{-1};
            int steps{0};
            std::string estimation;
            mutable bool mapDescribed{false};

            void add(CLI::App &app);
            /** \brief Loads the scenario and applies the overrides (validating them); with --map the scenario's
                name becomes NAME@MAPSTEM. The first load of a metric map prints describeMap() on stderr. */
            Scenario load() const;
            /** \brief Each robot's localizer: the scenario's `estimation:` section with --estimation applied. */
            LocalizerFactory localizer(const World &world) const;
        };
    }  // namespace cli
}  // namespace fleet

#endif
