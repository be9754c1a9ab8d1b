#include "bench/cli/ScenarioOptions.h"

#include <filesystem>
#include <iostream>

#include "core/Error.h"
#include "estimation/EkfLocalizer.h"
#include "estimation/EstimationConfig.h"

namespace fleet
{
    namespace cli
    {
        void ScenarioOptions::add(CLI::App &app)
        {
            app.add_option("scenario", scenario, "scenario YAML (default: the embedded default scenario)");
            app.add_option("--map", map, "map file replacing the scenario's (.map, .yaml ROS map, .grid)");
            if (robotList)
                app.add_option("--robots", robotCounts,
                               "numbers of robots, comma-separated: one campaign per number (starts drawn per seed)")
                    ->delimiter(',')
                    ->check(CLI::Range(1, 100000));
            else
                app.add_option("--robots", robots, "number of robots (starts drawn per seed)")
                    ->check(CLI::Range(1, 100000));
            app.add_option("--tasks", tasks, "number of generated tasks")->check(CLI::Range(0, 1000000));
            app.add_option("--steps", steps, "maximum number of steps")->check(CLI::Range(1, 100000000));
            app.add_option("--estimation", estimation,
                           "localization: off (true pose), dead-reckoning, gps, paper, gated (default: the scenario's, "
                           "else gated)");
        }

        LocalizerFactory ScenarioOptions::localizer(const World &world) const
        {
            std::optional<estimation::EstimationMode> mode;
            if (!estimation.empty())
                mode = estimation::parseMode(estimation, "--estimation");
            return estimation::scenarioLocalizerFactory(world, mode);
        }

        Scenario ScenarioOptions::load() const
        {
            Scenario sc = scenario.empty() ? defaultScenario() : loadScenario(scenario);
            if (!map.empty())
            {
                if (sc.units.metres)
                    throw InputError("--map", "the scenario's lengths are in metres of its own map (units: metres)");
                if (sc.map.cellFactor > 1)
                    throw InputError("--map", "the scenario's map.cell_size coarsens its own map");
                sc.map.file = map;
                // Logs, tables and figures name the map that ran: "default-warehouse@room-32-32-4".
                sc.name += "@" + std::filesystem::path(map).stem().string();
                if (sc.robotStarts.size() > 0 && robots == 0)
                    throw InputError("--map", "the scenario gives robot starts for its own map; pass --robots N too");
                if (!sc.tasks.empty() && tasks < 0)
                    throw InputError("--map", "the scenario lists tasks for its own map; pass --tasks M too");
            }
            if (robots > 0)
            {
                sc.robotStarts.clear();
                sc.robotCount = robots;
            }
            if (tasks >= 0 && sc.stream.enabled)
                throw InputError("--tasks", "the scenario's tasks are a stream (tasks.stream); change its arrivals");
            if (tasks >= 0)
            {
                sc.tasks.clear();
                sc.taskGenerator.count = tasks;
            }
            if (steps > 0)
                sc.maxSteps = steps;
            if (const std::string note = mapDescribed ? std::string() : describeMap(sc); !note.empty())
                std::cerr << note << "\n";
            mapDescribed = true;
            return sc;
        }
    }  // namespace cli
}  // namespace fleet
