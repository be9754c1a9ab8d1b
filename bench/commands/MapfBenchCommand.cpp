// `fleet mapf-bench`: registered MAPF planners (built-in or plugins) on the first K agents of a MovingAI scenario
// for each K given, through the stock ompl::tools::Benchmark over the joint grid space; one OMPL benchmark log
// for the suite (each run carries its agent count), which Debian's ompl_benchmark_statistics turns into a Planner
// Arena database; a summary table and plot against the number of agents.
#include <cctype>
#include <cmath>
#include <functional>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/Progress.h"
#include "bench/cli/ComponentOptions.h"
#include "bench/cli/Parse.h"
#include "bench/report/ContentHash.h"
#include "bench/report/Figure.h"
#include "bench/report/FleetBenchmark.h"
#include "bench/report/MapfSummary.h"
#include "bench/report/PeakMemory.h"
#include "core/Error.h"
#include "core/TravelTimes.h"
#include "core/io/MapIO.h"
#include "core/io/MovingAiScenario.h"
#include "planners/mapf/MapfSetup.h"
#include "planners/mapf/PlanCheck.h"
#include "planners/registry/ParamText.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/registry/PlannerSpec.h"

namespace fleet
{
    namespace
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;
        namespace ot = ompl::tools;

        /** One planner configuration (`--planner NAME:key=value,...`) and its run name. */
        struct PlannerConfig
        {
            ComponentSpec spec;
            std::string label;  // the run name: planner plus its parameters, a plain identifier
        };

        PlannerConfig parseConfig(const std::string &text)
        {
            PlannerConfig c{parseComponentSpec(text, "--planner"), ""};
            c.label = c.spec.name;
            for (const auto &p : c.spec.params)
            {
                std::string value = p.second;
                for (char &ch : value)
                    if (!std::isalnum(static_cast<unsigned char>(ch)))
                        ch = 'p';  // 1.2 -> 1p2: names stay plain identifiers
                c.label += "_" + p.first + value;
            }
            return c;
        }

        std::string stem(const std::string &path)
        {
            const auto slash = path.find_last_of('/');
            std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
            const auto dot = name.find_last_of('.');
            return dot == std::string::npos ? name : name.substr(0, dot);
        }

        /** What one instance (the first K agents of the scenario) adds to the experiment. */
        struct InstanceResult
        {
            ot::Benchmark::CompleteExperiment experiment;
            long socLowerBound{0};
        };

        /** Runs every configuration on the first K agents; each run is tagged with K, the instance's lower bound
            and the peak resident memory of the run (bench/report/PeakMemory.h). */
        InstanceResult benchmarkInstance(const OccupancyGrid &grid, const std::vector<ScenarioAgent> &agents,
                                         const std::vector<PlannerConfig> &configs,
                                         const ot::Benchmark::Request &request, const std::function<void()> &runDone)
        {
            planners::MapfProblem problem{grid, {}, {}};
            InstanceResult result;
            for (const ScenarioAgent &a : agents)
            {
                problem.starts.push_back(a.start);
                problem.goals.push_back(a.goal);
                result.socLowerBound += DistanceField(grid, a.goal).steps(a.start);
            }
            const auto omplProblem = planners::makeOmplProblem(problem, planners::PlannerSpace::Joint);
            og::SimpleSetup ss(omplProblem.si);
            ss.getProblemDefinition()->addStartState(omplProblem.pdef->getStartState(0));
            ss.setGoal(omplProblem.pdef->getGoal());
            FleetBenchmark benchmark(ss, "k" + std::to_string(agents.size()));
            ob::PlannerPtr first;
            for (const PlannerConfig &c : configs)
            {
                ob::PlannerPtr planner =
                    planners::PlannerRegistry::instance().create(c.spec.name, ss.getSpaceInformation());
                applyParams(planner->params(), c.spec.params, "--planner", c.spec.name);
                planner->setName(c.label);
                benchmark.addPlanner(planner);
                if (!first)
                    first = planner;
            }
            PeakMemory peak;
            benchmark.setPreRunEvent([&peak](const ob::PlannerPtr &) { peak.reset(); });
            // The plan of every run is re-checked (docs/mapf-model.md §3); costs are recorded only for valid plans.
            const std::string k = std::to_string(agents.size()), lowerBound = std::to_string(result.socLowerBound);
            benchmark.setPostRunEvent(
                [&](const ob::PlannerPtr &, ot::Benchmark::RunProperties &run)
                {
                    std::string soc, makespan, valid = "0";
                    if (ss.haveExactSolutionPath())
                    {
                        const auto paths = planners::decodePath(ss.getSolutionPath());
                        if (planners::checkPlan(problem, paths).empty())
                        {
                            valid = "1";
                            soc = std::to_string(planners::sumOfCosts(paths));
                            makespan = std::to_string(planners::makespan(paths));
                        }
                    }
                    run["sum_of_costs INTEGER"] = soc;
                    run["makespan INTEGER"] = makespan;
                    run["valid plan BOOLEAN"] = valid;
                    run["agents INTEGER"] = k;
                    run["soc_lower_bound INTEGER"] = lowerBound;
                    std::ostringstream mb;
                    mb << peak.peakMb();
                    run["peak_rss REAL"] = mb.str();
                    run["peak_rss_of_run BOOLEAN"] = peak.resetWorked() ? "1" : "0";
                    runDone();
                });
            ss.setPlanner(first);  // pitfall 13: no default planner allocation
            benchmark.benchmark(request);
            result.experiment = benchmark.getRecordedExperimentData();
            return result;
        }

        /** Appends one instance's runs to the experiment of the whole suite (planners in the same order). */
        void mergeInstance(ot::Benchmark::CompleteExperiment &suite, const ot::Benchmark::CompleteExperiment &instance)
        {
            if (suite.planners.empty())
            {
                suite.planners = instance.planners;
                suite.maxTime = instance.maxTime;
                suite.maxMem = instance.maxMem;
                suite.startTime = instance.startTime;
                suite.seed = instance.seed;
                suite.host = instance.host;
                suite.cpuInfo = instance.cpuInfo;
                suite.setupInfo = instance.setupInfo;
                suite.totalDuration = instance.totalDuration;
                return;
            }
            suite.totalDuration += instance.totalDuration;
            for (std::size_t p = 0; p < suite.planners.size(); ++p)
            {
                auto &to = suite.planners[p];
                const auto &from = instance.planners.at(p);
                to.runs.insert(to.runs.end(), from.runs.begin(), from.runs.end());
                to.runsProgressData.insert(to.runsProgressData.end(), from.runsProgressData.begin(),
                                           from.runsProgressData.end());
            }
        }

        /** The runs of the suite for the summary table and plot. */
        std::vector<MapfRunRecord> summaryRecords(const ot::Benchmark::CompleteExperiment &suite)
        {
            std::vector<MapfRunRecord> records;
            auto number = [](const ot::Benchmark::RunProperties &run, const std::string &key)
            {
                const auto it = run.find(key);
                return it == run.end() || it->second.empty() ? std::nan("") : std::stod(it->second);
            };
            for (const auto &planner : suite.planners)
                for (const auto &run : planner.runs)
                {
                    MapfRunRecord r;
                    // OMPL's benchmark names a geometric planner "geometric_<name>"; the table shows the name.
                    const std::string prefix = "geometric_";
                    r.planner = planner.name.rfind(prefix, 0) == 0 ? planner.name.substr(prefix.size()) : planner.name;
                    r.agents = static_cast<int>(number(run, "agents INTEGER"));
                    r.solved = number(run, "valid plan BOOLEAN") == 1.0;
                    r.time = number(run, "time REAL");
                    r.sumOfCosts = r.solved ? number(run, "sum_of_costs INTEGER") : std::nan("");
                    r.lowerBound = number(run, "soc_lower_bound INTEGER");
                    records.push_back(r);
                }
            return records;
        }

        int mapfBenchCommand(const std::vector<std::string> &args)
        {
            CLI::App app(
                "Benchmark registered MAPF planners on MovingAI instances with ompl::tools::Benchmark; one "
                "OMPL benchmark log per instance (convert with ompl_benchmark_statistics LOG... -d out.db).",
                "fleet mapf-bench");
            std::string mapPath, scenPath, outDir = ".";
            std::vector<std::string> plannerItems;
            cli::PluginOptions plugins;
            std::vector<std::size_t> agentCounts;
            double timeLimit = 30.0, memoryMb = 4096.0;
            unsigned int runs = 1;
            std::uint64_t seed = 1;
            bool verbose = false;
            app.add_option("--map", mapPath, "MovingAI .map file")->required();
            app.add_option("--scen", scenPath, "MovingAI .scen file")->required();
            app.add_option("--agents", agentCounts, "agent counts K (first K lines of the .scen), all in one log")
                ->required();
            app.add_option("--planner", plannerItems,
                           "planner configuration NAME or NAME:key=value,... (repeatable; default CBS)");
            plugins.add(app);
            app.add_option("--runs", runs, "runs per planner")->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--time-limit", timeLimit, "seconds per run, more than 0 and at most 1e6")
                ->capture_default_str()
                ->check(CLI::Range(1e-6, 1e6));
            app.add_option("--memory", memoryMb, "MB per run")->capture_default_str()->check(CLI::PositiveNumber);
            app.add_option("--seed", seed, "OMPL random seed recorded in the log")->capture_default_str();
            app.add_option("--output-dir", outDir, "directory for the log <scen>.log")->capture_default_str();
            std::string table, plot;
            app.add_option("--table", table,
                           "also write the summary table (per planner and agent count: success rate, mean time, "
                           "SoC / lower bound) as Markdown to FILE (- for stdout)");
            app.add_option("--plot", plot,
                           "also plot success rate, mean time and SoC / lower bound against agents into FILE "
                           "(.png, .svg or .pdf)");
            app.add_flag("--verbose", verbose, "keep OMPL's informational output");
            bool quiet = false;
            app.add_flag("--quiet", quiet, "no progress line on stderr");
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            if (!(timeLimit >= 1e-6 && timeLimit <= 1e6))  // also NaN, which the range check lets through
                throw InputError("--time-limit", "must be a number of seconds in [1e-6, 1e6]");
            ompl::RNG::setSeed(seed);  // before any sampler exists
            if (!verbose)
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            plugins.load();
            cli::prepareOutputDirectory(outDir, "--output-dir");  // before any run, not after the first instance
            const cli::OutputFile tableFile(table, "--table");
            if (!plot.empty())
                checkFigurePath(plot);
            const cli::OutputFile plotFile(plot, "--plot");
            if (plannerItems.empty())
                plannerItems.push_back("CBS");
            std::vector<PlannerConfig> configs;
            for (const std::string &item : plannerItems)
            {
                configs.push_back(parseConfig(item));
                planners::checkJointPlannerSpec(configs.back().spec,
                                                "--planner");  // bad names and parameters throw here
            }
            const OccupancyGrid grid = readMovingAiMap(mapPath);
            const auto scenario = readMovingAiScenario(scenPath);
            ot::Benchmark::Request request;
            request.maxTime = timeLimit;
            request.maxMem = memoryMb;
            request.runCount = runs;
            request.simplify = false;           // pitfall 3
            request.saveConsoleOutput = false;  // pitfall 5
            request.displayProgress = false;
            cli::Progress progress("fleet mapf-bench", agentCounts.size() * configs.size() * runs, "runs", quiet);
            std::size_t done = 0;
            // One experiment for the whole suite: every run carries its agent count, so Planner Arena and the
            // summary plot the planners against the number of agents.
            const std::string name = stem(scenPath);
            FleetBenchmarkLog suite(name);
            auto &exp = suite.experiment();
            std::string counts;
            for (std::size_t k : agentCounts)
            {
                const auto agents = scenarioInstance(scenario, k, grid, scenPath);
                mergeInstance(
                    exp,
                    benchmarkInstance(grid, agents, configs, request, [&] { progress.update(++done); }).experiment);
                counts += (counts.empty() ? "" : ",") + std::to_string(k);
            }
            progress.finish();
            exp.name = name;
            exp.runCount = runs * static_cast<unsigned int>(agentCounts.size());  // runs of each planner
            exp.parameters["agent_counts TEXT"] = counts;
            exp.parameters["map_cells INTEGER"] = std::to_string(grid.freeCount());
            exp.parameters["map_file TEXT"] = mapPath;
            exp.parameters["map_hash TEXT"] = fileContentHash(mapPath, "--map");
            exp.parameters["scen_file TEXT"] = scenPath;
            exp.parameters["scen_hash TEXT"] = fileContentHash(scenPath, "--scen");
            exp.setupInfo = "fleet " + std::string(FLEET_VERSION_FULL) + " mapf-bench: map " + mapPath + ", scen " +
                            scenPath + ", agents " + counts + "\n" + exp.setupInfo;
            std::ostringstream text;
            if (!suite.saveResultsToStream(text))
                throw RuntimeFailure("the OMPL benchmark writer refused the log");
            const std::string log = outDir + "/" + name + ".log";
            cli::OutputFile(log, "--output-dir").write(text.str());
            std::cout << "fleet mapf-bench: " << log << '\n';
            const auto rows = summarizeMapfRuns(summaryRecords(exp));
            std::ostringstream title;
            title << "### " << name << " on " << stem(mapPath) << ": " << runs << (runs == 1 ? " run" : " runs")
                  << " per planner and agent count, time limit " << timeLimit << " s";
            if (!table.empty())
                tableFile.write(mapfSummaryTable(title.str(), rows));
            if (!plot.empty())
                drawMapfSummaryPlot(plot, name + " on " + stem(mapPath), rows);
            return 0;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(mapfbench, "mapf-bench", "OMPL benchmark log of MAPF planners on MovingAI instances",
                           mapfBenchCommand);
}  // namespace fleet
