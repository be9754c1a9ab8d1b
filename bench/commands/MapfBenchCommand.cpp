// `fleet mapf-bench`: registered MAPF planners (built-in or plugins) on the first K agents of a MovingAI scenario
// for each K given, through the stock ompl::tools::Benchmark over the joint grid space; one OMPL benchmark log
// for the suite (each run carries its agent count), which Debian's ompl_benchmark_statistics turns into a Planner
// Arena database; a summary table and plot against the number of agents, also from existing logs (--from-logs).
// An interrupt (SIGINT, SIGTERM) or --max-runs stops the suite at the next run boundary; the log then holds the
// runs done and says so.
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
#include <ompl/util/Time.h>
#include <ompl/util/RandomNumbers.h>

#include "bench/cli/Command.h"
#include "bench/cli/Interrupt.h"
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
            bool stopped{false};  ///< \e stop fired: the runs before it are recorded, no later one ran
        };

        /** Thrown from the benchmark's pre-run event to leave Benchmark::benchmark() between runs (not a
            std::runtime_error, which OMPL catches and reports there). */
        struct StopRequested
        {
        };

        /** Runs every configuration on the first K agents; each run is tagged with K, the instance's lower bound
            and the peak resident memory of the run (bench/report/PeakMemory.h). Before each run \e stop is asked;
            when it says so, no further run starts and the runs done so far are returned. */
        InstanceResult benchmarkInstance(const OccupancyGrid &grid, const std::vector<ScenarioAgent> &agents,
                                         const std::vector<PlannerConfig> &configs,
                                         const ot::Benchmark::Request &request, const std::function<void()> &runDone,
                                         const std::function<bool()> &stop)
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
            benchmark.setPreRunEvent(
                [&peak, &stop](const ob::PlannerPtr &)
                {
                    if (stop())
                        throw StopRequested{};
                    peak.reset();
                });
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
            try
            {
                benchmark.benchmark(request);
            }
            catch (const StopRequested &)
            {
                // Benchmark::benchmark() silenced OMPL's output for the runs and restores it only at its end.
                ompl::msg::restorePreviousOutputHandler();
                result.stopped = true;
            }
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
            for (const auto &planner : suite.planners)
                for (const auto &run : planner.runs)
                    records.push_back(mapfRunRecord(planner.name, run));
            return records;
        }

        /** Writes the summary table (\e table: a checked output, unused when \e tablePath is empty) and plot. */
        void writeSummary(const std::vector<MapfSummaryRow> &rows, const std::string &heading,
                          const std::string &plotTitle, const std::string &tablePath, const cli::OutputFile &table,
                          const std::string &plot)
        {
            if (!tablePath.empty())
                table.write(mapfSummaryTable(heading, rows));
            if (!plot.empty())
                drawMapfSummaryPlot(plot, plotTitle, rows);
        }

        /** `--from-logs`: the summary table and plot of runs already recorded (one suite, possibly in parts). */
        int summaryFromLogs(const std::vector<std::string> &logs, const std::string &tablePath,
                            const cli::OutputFile &table, const std::string &plot)
        {
            const MapfLogContents contents = readMapfBenchmarkLogs(logs);
            for (const std::string &log : contents.incomplete)
                std::cerr << "fleet mapf-bench: " << log << " is the log of a suite that was stopped before its end\n";
            if (contents.versions.size() > 1)
                std::cerr << "fleet mapf-bench: the logs were written by different fleet builds ("
                          << contents.versions.front() << ", " << contents.versions.back()
                          << (contents.versions.size() > 2 ? ", ..." : "") << ")\n";
            const std::string on = contents.experiment + " on " + stem(contents.mapFile);
            std::ostringstream heading;
            heading << "### " << on << ": " << contents.runs.size() << " runs from " << logs.size()
                    << (logs.size() == 1 ? " log" : " logs") << ", time limit " << contents.timeLimit << " s";
            const auto rows = summarizeMapfRuns(contents.runs);
            if (tablePath != "-")
                std::cout << mapfSummaryTable(heading.str(), rows);
            writeSummary(rows, heading.str(), on, tablePath, table, plot);
            return 0;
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
            app.add_option("--map", mapPath, "MovingAI .map file (required unless --from-logs)");
            app.add_option("--scen", scenPath, "MovingAI .scen file (required unless --from-logs)");
            app.add_option("--agents", agentCounts,
                           "agent counts K (first K lines of the .scen), all in one log (required unless --from-logs)");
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
            std::size_t maxRuns = 0;
            app.add_option("--max-runs", maxRuns,
                           "stop after this many runs in all, as an interrupt does: the log holds the runs done "
                           "(0: no limit)")
                ->capture_default_str();
            std::vector<std::string> fromLogs;
            app.add_option("--from-logs", fromLogs,
                           "run nothing: the summary table (stdout, and --table) and --plot of the runs in these "
                           "logs of one suite (parts of it with other agent counts may be pooled; other maps, "
                           "scenarios, time limits or settings are refused)");
            app.add_flag("--verbose", verbose, "keep OMPL's informational output");
            bool quiet = false;
            app.add_flag("--quiet", quiet, "no progress line on stderr");
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            if (!fromLogs.empty())
            {
                for (const char *option : {"--map", "--scen", "--agents", "--planner", "--plugin", "--runs",
                                           "--time-limit", "--memory", "--seed", "--output-dir", "--max-runs"})
                    if (app.count(option) > 0)
                        throw InputError(option, "--from-logs runs nothing, so it cannot apply");
                const cli::OutputFile tableFile(table, "--table");
                if (!plot.empty())
                    checkFigurePath(plot);
                const cli::OutputFile plotFile(plot, "--plot");
                return summaryFromLogs(fromLogs, table, tableFile, plot);
            }
            for (const auto &[option, given] : {std::pair<const char *, bool>{"--map", !mapPath.empty()},
                                                {"--scen", !scenPath.empty()},
                                                {"--agents", !agentCounts.empty()}})
                if (!given)
                    throw InputError(option, "is required (unless --from-logs)");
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
            const std::size_t planned = agentCounts.size() * configs.size() * runs;
            cli::Progress progress("fleet mapf-bench", planned, "runs", quiet);
            std::size_t done = 0;
            const cli::InterruptGuard interrupt;  // from here a signal stops the suite between runs
            auto stop = [&] { return interrupt.signal() != 0 || (maxRuns > 0 && done >= maxRuns); };
            const ompl::time::point suiteStart = ompl::time::now();
            // One experiment for the whole suite: every run carries its agent count, so Planner Arena and the
            // summary plot the planners against the number of agents.
            const std::string name = stem(scenPath);
            FleetBenchmarkLog suite(name);
            auto &exp = suite.experiment();
            std::string counts;
            for (std::size_t k : agentCounts)
            {
                counts += (counts.empty() ? "" : ",") + std::to_string(k);
                if (stop())
                    continue;
                const auto agents = scenarioInstance(scenario, k, grid, scenPath);
                mergeInstance(exp, benchmarkInstance(
                                       grid, agents, configs, request, [&] { progress.update(++done); }, stop)
                                       .experiment);
            }
            progress.finish();
            exp.name = name;
            exp.totalDuration = ompl::time::seconds(ompl::time::now() - suiteStart);
            // Runs of each planner: what the log holds (the most any planner has when the suite was stopped, each
            // planner's own count being its number of run lines).
            exp.runCount = 0;
            for (const auto &planner : exp.planners)
                exp.runCount = std::max(exp.runCount, static_cast<unsigned int>(planner.runs.size()));
            const bool complete = done == planned;
            std::string stopReason;
            if (!complete)
                stopReason = interrupt.signal() != 0 ? std::string(interrupt.signalName())
                                                     : "--max-runs " + std::to_string(maxRuns);
            exp.parameters["complete BOOLEAN"] = complete ? "1" : "0";
            exp.parameters["agent_counts TEXT"] = counts;
            exp.parameters["map_cells INTEGER"] = std::to_string(grid.freeCount());
            exp.parameters["map_file TEXT"] = mapPath;
            exp.parameters["map_hash TEXT"] = fileContentHash(mapPath, "--map");
            exp.parameters["scen_file TEXT"] = scenPath;
            exp.parameters["scen_hash TEXT"] = fileContentHash(scenPath, "--scen");
            exp.setupInfo = "fleet " + std::string(FLEET_VERSION_FULL) + " mapf-bench: map " + mapPath + ", scen " +
                            scenPath + ", agents " + counts + "\n" +
                            (complete ? std::string()
                                      : "STOPPED (" + stopReason + "): " + std::to_string(done) + " of " +
                                            std::to_string(planned) + " runs recorded\n") +
                            exp.setupInfo;
            std::ostringstream text;
            if (!suite.saveResultsToStream(text))
                throw RuntimeFailure("the OMPL benchmark writer refused the log");
            const std::string log = outDir + "/" + name + ".log";
            cli::OutputFile(log, "--output-dir").write(text.str());
            std::cout << "fleet mapf-bench: " << log << '\n';
            if (!complete)
                std::cerr << "fleet mapf-bench: stopped (" << stopReason << ") after " << done << " of " << planned
                          << " runs; " << log << " holds them\n";
            const auto rows = summarizeMapfRuns(summaryRecords(exp));
            std::ostringstream title;
            title << "### " << name << " on " << stem(mapPath) << ": " << runs << (runs == 1 ? " run" : " runs")
                  << " per planner and agent count, time limit " << timeLimit << " s";
            if (!complete)
                title << " (stopped after " << done << " of " << planned << " runs)";
            writeSummary(rows, title.str(), name + " on " + stem(mapPath), table, tableFile, plot);
            // Interrupted: the shell's convention for a process ended by a signal, after the log is written.
            return interrupt.signal() != 0 ? 128 + interrupt.signal() : 0;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(mapfbench, "mapf-bench", "OMPL benchmark log of MAPF planners on MovingAI instances",
                           mapfBenchCommand);
}  // namespace fleet
