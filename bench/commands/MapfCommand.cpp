// `fleet mapf`: one MovingAI MAPF instance (first K agents of a .scen) through any registered planner, with the
// schedule YAML of libMultiRobotPlanning, a JSON summary, a replay page and a PlanViz file.
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>

#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/Parse.h"
#include "bench/cli/PluginOptions.h"
#include "bench/cli/Progress.h"
#include "bench/report/MapfReplay.h"
#include "bench/report/PlanViz.h"
#include "core/ComponentSpec.h"
#include "core/Error.h"
#include "core/io/LibMrpInstance.h"
#include "core/io/MapIO.h"
#include "core/io/MovingAiScenario.h"
#include "planners/mapf/ScheduleYaml.h"
#include "planners/mapf/SolveMapf.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/registry/PlannerSpec.h"
#include "planners/search/GridSearch.h"

namespace fleet
{
    namespace
    {
        constexpr int kExitUnsolved = 3;  // distinct from bad input (2)

        std::string plannerHelp()
        {
            std::string text = "planner (registered: ";
            bool first = true;
            for (const auto &name : planners::PlannerRegistry::instance().names())
            {
                text += (first ? "" : "; ") + name + " = " + planners::PlannerRegistry::instance().info(name).guarantee;
                first = false;
            }
            return text + ")";
        }

        void writeText(const std::string &target, const std::string &text)
        {
            cli::OutputFile(target, "output").write(text);
        }

        /** solveMapf() with a progress line on stderr while it runs longer than a second: the seconds spent of
            the time limit (a single solve has no finer measure of progress that every planner reports). */
        planners::MapfResult solveWithProgress(const std::string &planner, const planners::MapfProblem &problem,
                                               const std::map<std::string, std::string> &params, double timeLimit,
                                               bool quiet)
        {
            cli::Progress progress("fleet mapf: " + planner + " solving",
                                   static_cast<std::size_t>(std::ceil(timeLimit)), "s of the time limit", quiet);
            std::mutex mutex;
            std::condition_variable wake;
            bool solving = true;
            const auto start = std::chrono::steady_clock::now();
            std::thread watcher(
                [&]
                {
                    std::unique_lock<std::mutex> lock(mutex);
                    while (!wake.wait_for(lock, std::chrono::milliseconds(200), [&] { return !solving; }))
                        progress.update(static_cast<std::size_t>(
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
                });
            struct Stop  // the watcher ends however solveMapf returns
            {
                std::mutex &mutex;
                std::condition_variable &wake;
                bool &solving;
                std::thread &watcher;
                ~Stop()
                {
                    {
                        std::lock_guard<std::mutex> lock(mutex);
                        solving = false;
                    }
                    wake.notify_all();
                    watcher.join();
                }
            } stop{mutex, wake, solving, watcher};
            return planners::solveMapf(planner, problem, params, timeLimit);
        }

        int mapfCommand(const std::vector<std::string> &args)
        {
            CLI::App app("Solve a MovingAI MAPF instance (the first K agents of a .scen) with a registered planner.",
                         "fleet mapf");
            std::string mapPath, scenPath, plannerText = "CBS", output, json, replay;
            cli::PluginOptions plugins;
            std::size_t agents = 0;
            double timeLimit = 30.0;
            std::string instancePath, exportInstance, planviz;
            app.add_option("--map", mapPath, "MovingAI .map file");
            app.add_option("--scen", scenPath, "MovingAI .scen file");
            app.add_option("--agents", agents, "number of agents K: the first K lines of the .scen");
            app.add_option("--instance", instancePath,
                           "libMultiRobotPlanning input YAML instead of --map/--scen/--agents (docs/mapf-model.md)");
            app.add_option("--export-instance", exportInstance,
                           "write the instance as libMultiRobotPlanning input YAML to FILE (- = stdout)");
            app.add_option("--planviz", planviz,
                           "write the plan as League of Robot Runners output JSON for PlanViz to FILE (- = stdout)");
            plugins.add(app);
            app.add_option("--planner", plannerText, "NAME or NAME:key=value,...: " + plannerHelp())
                ->capture_default_str();
            cli::addRemovedOption(app, "--param", "write planner parameters as --planner NAME:key=value,key=value");
            app.add_option("--time-limit", timeLimit, "seconds, more than 0 and at most 1e6")
                ->capture_default_str()
                ->check(CLI::Range(1e-6, 1e6));
            app.add_option("--output", output, "write libMultiRobotPlanning's schedule YAML to FILE (- = stdout)");
            app.add_option("--json", json, "write a JSON summary to FILE, or - for stdout");
            app.add_option("--replay", replay, "write an animated replay of the plan, one self-contained HTML file");
            bool verbose = false, quiet = false;
            app.add_flag("--verbose", verbose, "show OMPL's informational messages");
            app.add_flag("--quiet", quiet, "no progress line on stderr while the planner runs");
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            if (!(timeLimit >= 1e-6 && timeLimit <= 1e6))  // also NaN, which the range check lets through
                throw InputError("--time-limit", "must be a number of seconds in [1e-6, 1e6]");
            ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
            plugins.load();
            const ComponentSpec spec = parseComponentSpec(plannerText, "--planner");
            planners::checkPlannerSpec(spec, "--planner");  // unknown names, parameters and bad values
            const std::string &planner = spec.name;
            const std::map<std::string, std::string> params = spec.paramMap();
            const planners::PlannerInfo info = planners::PlannerRegistry::instance().info(planner);

            // Every output is checked before any work.
            for (const auto &[target, option] :
                 std::vector<std::pair<std::string, std::string>>{{output, "--output"},
                                                                  {json, "--json"},
                                                                  {replay, "--replay"},
                                                                  {planviz, "--planviz"},
                                                                  {exportInstance, "--export-instance"}})
                cli::OutputFile(target, option);
            int toStdout = 0;
            for (const std::string *target : {&output, &json, &exportInstance, &planviz})
                toStdout += *target == "-";
            if (toStdout > 1)
                throw InputError("--output",
                                 "only one of --output, --json, --export-instance and --planviz may "
                                 "write to stdout (-); give the others file names");
            const bool fromMovingAi = !mapPath.empty() || !scenPath.empty() || agents > 0;
            if (fromMovingAi == !instancePath.empty())
                throw InputError("--instance", "give either --instance FILE.yaml or all of --map, --scen and --agents");
            if (fromMovingAi && (mapPath.empty() || scenPath.empty() || agents == 0))
                throw InputError(mapPath.empty()    ? "--map"
                                 : scenPath.empty() ? "--scen"
                                                    : "--agents",
                                 "--map, --scen and --agents (at least 1) go together");
            LibMrpInstance instance;
            if (fromMovingAi)
            {
                instance.grid = readMovingAiMap(mapPath);
                for (const ScenarioAgent &a :
                     scenarioInstance(readMovingAiScenario(scenPath), agents, instance.grid, scenPath))
                {
                    instance.starts.push_back(a.start);
                    instance.goals.push_back(a.goal);
                }
            }
            else
            {
                instance = readLibMrpInstance(instancePath);
                agents = instance.starts.size();
            }
            if (!exportInstance.empty())
            {
                std::ostringstream yaml;
                writeLibMrpInstance(yaml, instance);
                writeText(exportInstance, yaml.str());
            }
            planners::MapfProblem problem{instance.grid, instance.starts, instance.goals};
            // Lower bounds: each agent's shortest path by A* with the Manhattan heuristic, which expands a part of
            // the map where a BFS from the goal would cover all of it (the planner builds its own tables).
            long socLowerBound = 0, makespanLowerBound = 0;
            for (std::size_t i = 0; i < problem.agentCount(); ++i)
            {
                const auto path = planners::gridAStar(problem.grid, problem.starts[i], problem.goals[i]);
                const long d = path ? static_cast<long>(path->size()) - 1 : -1;
                if (d < 0)
                    throw InputError(instancePath.empty() ? scenPath : instancePath,
                                     "agent " + std::to_string(i) + " cannot reach its goal");
                socLowerBound += d;
                makespanLowerBound = std::max(makespanLowerBound, d);
            }
            const std::string instanceName = fromMovingAi ? std::filesystem::path(mapPath).filename().string() + " - " +
                                                                std::filesystem::path(scenPath).filename().string()
                                                          : std::filesystem::path(instancePath).filename().string();

            const planners::MapfResult result = solveWithProgress(planner, problem, params, timeLimit, quiet);
            if (!output.empty() && result.solved())
            {
                std::ostringstream yaml;
                planners::writeScheduleYaml(yaml, result);
                writeText(output, yaml.str());
            }
            if (!replay.empty() && !result.solved())
                std::cerr << "fleet mapf: no replay written to " << replay << ": the instance was not solved\n";
            if (!replay.empty() && result.solved())
                writeMapfReplay(replay, problem, result,
                                planner + " - " + instanceName + " - " + std::to_string(agents) + " agents");
            if (!planviz.empty() && !result.solved())
                std::cerr << "fleet mapf: no PlanViz file written to " << planviz << ": the instance was not solved\n";
            if (!planviz.empty() && result.solved())
            {
                std::ostringstream text;
                writePlanVizJson(text, problem, result);
                writeText(planviz, text.str());
            }
            nlohmann::ordered_json j;
            j["solved"] = result.solved();
            j["status"] = planners::toString(result.status);
            j["sum_of_costs"] = result.solved() ? nlohmann::json(result.sumOfCosts) : nlohmann::json(nullptr);
            j["makespan"] = result.solved() ? nlohmann::json(result.makespan) : nlohmann::json(nullptr);
            j["runtime_s"] = result.runtimeSeconds;
            if (result.firstSolutionSeconds >= 0.0)
                j["first_solution_s"] = result.firstSolutionSeconds;
            j["high_level_expanded"] = result.highLevelExpanded;
            j["low_level_expanded"] = result.lowLevelExpanded;
            j["progress"] = result.progress;
            j["planner"] = planner;
            j["guarantee"] = info.guarantee;
            j["params"] = params;
            if (fromMovingAi)
            {
                j["map"] = mapPath;
                j["scen"] = scenPath;
            }
            else
                j["instance"] = instancePath;
            j["agents"] = agents;
            j["time_limit_s"] = timeLimit;
            j["sum_of_costs_lower_bound"] = socLowerBound;
            j["makespan_lower_bound"] = makespanLowerBound;
            if (result.solved() && socLowerBound > 0)
                j["soc_over_lower_bound"] = static_cast<double>(result.sumOfCosts) / socLowerBound;
            if (!result.message.empty())
                j["message"] = result.message;
            if (!json.empty())
                writeText(json, j.dump(2) + "\n");
            std::ostream &log = toStdout ? std::cerr : std::cout;
            log << "fleet mapf: " << planner << " on " << agents << " agents: " << planners::toString(result.status);
            if (result.solved())
                log << ", sum of costs " << result.sumOfCosts << " (lower bound " << socLowerBound << "), makespan "
                    << result.makespan;
            log << ", " << result.runtimeSeconds << " s";
            if (!result.message.empty())
                log << " (" << result.message << ")";
            log << '\n';
            return result.solved() ? 0 : kExitUnsolved;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(mapf, "mapf", "solve a MovingAI MAPF instance with CBS, ECBS, ...", mapfCommand);
}  // namespace fleet
