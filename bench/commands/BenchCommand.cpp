// `fleet bench`: every policy on the same episodes through OMPL's benchmark log, Table I as Markdown, box plots
// (paper Table I).
#include <fstream>
#include <iostream>
#include <sstream>

#include "allocation/policies/CoordinatedPresets.h"
#include "allocation/policies/Policy.h"
#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/ComponentOptions.h"
#include "bench/cli/Parse.h"
#include "bench/cli/ScenarioOptions.h"
#include "bench/report/BoxPlot.h"
#include "bench/report/PolicyBenchmark.h"
#include "bench/report/Table.h"
#include "core/Error.h"
#include "estimation/EstimationConfig.h"

namespace fleet
{
    namespace
    {
        std::vector<std::string> splitList(const std::string &text)
        {
            std::vector<std::string> items;
            std::istringstream in(text);
            std::string item;
            while (std::getline(in, item, ','))
            {
                const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
                if (b == std::string::npos)
                    throw InputError("--policies", "empty name in '" + text + "'");
                items.push_back(item.substr(b, e - b + 1));
            }
            if (items.empty())
                throw InputError("--policies", "empty list");
            return items;
        }

        /** The policies to run: the registered ones by name (unknown names fail here, before any episode). */
        std::vector<BenchmarkPolicy> selectPolicies(const std::string &list)
        {
            const PolicyRegistry &registry = PolicyRegistry::instance();
            const std::vector<std::string> names = list.empty() ? registry.names() : splitList(list);
            std::vector<BenchmarkPolicy> selected;
            for (const std::string &name : names)
            {
                registry.info(name, "--policies");  // unknown names throw, listing the known ones
                BenchmarkPolicy bp;
                bp.name = name;
                bp.make = [name](const World &world) { return makePolicy(name, world); };
                selected.push_back(std::move(bp));
            }
            return selected;
        }

        /** The coordinated policy of --allocator and --planner (scoba and PMCBS where one is not given), named after
            them; built once here so that a bad component fails before any episode. */
        BenchmarkPolicy composedPolicy(const PolicyOptions &options)
        {
            const std::string name = makeCoordinatedPolicy(options)->name();
            BenchmarkPolicy bp;
            bp.name = name;
            bp.make = [options](const World &) { return makeCoordinatedPolicy(options); };
            const PolicyOptions resolved = withCoordinatedDefaults(options);
            bp.settings.push_back({"allocator", toString(resolved.allocator)});
            bp.settings.push_back({"planner", toString(resolved.planner)});
            return bp;
        }

        /** With the default list (every registered policy), a policy that cannot be built in this installation
            (e.g. `rl` without its Q-table) is left out with a warning instead of failing the whole benchmark; a
            policy asked for by name fails with exit code 2. */
        std::vector<BenchmarkPolicy> dropUnavailable(std::vector<BenchmarkPolicy> selected, const Scenario &scenario,
                                                     std::uint64_t seed)
        {
            const World world = buildWorld(scenario, seed);
            std::vector<BenchmarkPolicy> available;
            for (BenchmarkPolicy &p : selected)
                try
                {
                    p.make(world);
                    available.push_back(std::move(p));
                }
                catch (const InputError &e)
                {
                    std::cerr << "fleet bench: leaving out policy " << p.name << ": " << e.what() << '\n';
                }
            return available;
        }

        /** The localization mode the runs use: the scenario's `estimation:` section with --estimation applied
            (validated here, before any episode). */
        std::string estimationMode(const Scenario &sc, const cli::ScenarioOptions &o)
        {
            estimation::EstimationConfig config =
                sc.estimation ? estimation::fromYaml(sc.estimation, sc.source) : estimation::EstimationConfig{};
            if (!o.estimation.empty())
                config.mode = estimation::parseMode(o.estimation, "--estimation");
            return estimation::modeName(config.mode);
        }

        /** `--from-logs`: Table I and box plots of runs already recorded (the merged shards of a campaign). */
        int tableFromLogs(const std::vector<std::string> &logs, const cli::OutputFile &table, const std::string &plots,
                          bool timing)
        {
            const BenchmarkLogContents contents = readBenchmarkLogs(logs);
            for (const std::string &log : contents.incomplete)
                std::cerr << "fleet bench: " << log
                          << " is the log of a campaign that did not finish (fleet bench --resume finishes it)\n";
            std::ostringstream title;
            title << "### Table I - " << contents.experiment << ": " << contents.runs.size() << " runs from "
                  << logs.size() << (logs.size() == 1 ? " log" : " logs");
            const std::string text = benchmarkTable(title.str(), contents.policies, contents.runs, timing);
            std::cout << text;
            table.write(text);
            if (!plots.empty())
                writeBoxPlots(plots, contents.policies, tableRows(contents.policies, contents.runs, timing),
                              contents.experiment);
            return 0;
        }

        int benchCommand(const std::vector<std::string> &args)
        {
            CLI::App app("Benchmark policies on the same episodes: OMPL benchmark log, Table I, box plots.",
                         "fleet bench");
            cli::ScenarioOptions scenarioOptions;
            scenarioOptions.add(app);
            PolicyBenchmarkOptions options;
            std::string policyList, log, table, plots, shard = "0/1";
            cli::PolicyComponentOptions components;
            cli::PluginOptions plugins;
            std::vector<std::string> fromLogs;
            bool timing = false, quiet = false;
            app.add_option("--episodes", options.episodes, "number of episodes (all shards together)")
                ->capture_default_str();
            app.add_option("--policies", policyList,
                           "comma-separated policies (default: all: " + policyNames() +
                               "); --allocator/--planner add one coordinated policy of those after them");
            app.add_option("--seed", options.seed, "episode e uses seed S + e for world, tasks, starts and noise")
                ->capture_default_str();
            app.add_option("--log", log, "write the OMPL benchmark log (for ompl_benchmark_statistics) to FILE");
            app.add_option("--table", table, "also write the Markdown table to FILE");
            app.add_option("--plots", plots, "write one box plot PNG per metric into DIR");
            app.add_option("--shard", shard, "run only episodes e with e mod N = I (I/N, 0 <= I < N)")
                ->capture_default_str();
            app.add_option("--episode-time-limit", options.episodeTimeLimit,
                           "wall-clock seconds per run before it is recorded as a timeout")
                ->capture_default_str();
            components.add(app);
            plugins.add(app);
            app.add_option("--from-logs", fromLogs,
                           "run nothing: the table (and --plots) of the runs in these logs, e.g. a campaign's shards")
                ->check(CLI::ExistingFile);
            app.add_flag("--timing", timing, "add the planning-time row (wall clock, not reproducible) to the table");
            app.add_flag("--quiet", quiet, "no progress lines on stderr");
            bool resume = false;
            app.add_flag(
                "--resume", resume,
                "finish the campaign of --log: keep the runs it (and its journal) holds, run the missing ones");
            if (const int rc = cli::parse(app, args); rc >= 0)
                return rc;
            // Every output is checked before any work, so a campaign never fails at its end for a bad path.
            const cli::OutputFile tableFile(table, "--table");
            const cli::OutputFile logFile(log, "--log");
            if (!plots.empty())
                cli::prepareOutputDirectory(plots, "--plots");
            if (resume && log.empty())
                throw InputError("--resume", "needs --log LOG, the log of the campaign to finish");
            if (!fromLogs.empty())
            {
                if (components.given() || !policyList.empty())
                    throw InputError("--from-logs",
                                     "runs nothing, so --policies, --allocator and --planner cannot apply");
                if (!log.empty() || resume)
                    throw InputError("--from-logs", "runs nothing, so --log and --resume cannot apply");
                return tableFromLogs(fromLogs, tableFile, plots, timing);
            }
            if (options.episodes < 1 || options.episodes > cli::kMaxEpisodes)
                throw InputError("--episodes", "must be in [1, " + std::to_string(cli::kMaxEpisodes) + "], got " +
                                                   std::to_string(options.episodes));
            options.shard = parseShard(shard);
            if (!(options.episodeTimeLimit >= 1e-6 && options.episodeTimeLimit <= 1e6))
                throw InputError("--episode-time-limit", "must be a number of seconds in [1e-6, 1e6]");

            plugins.load();
            const PolicyOptions policyOptions = components.parse();
            const Scenario scenario = scenarioOptions.load();
            std::vector<BenchmarkPolicy> selected = selectPolicies(policyList);
            if (components.given())
            {
                BenchmarkPolicy composed = composedPolicy(policyOptions);
                if (policyList.empty())
                    selected = dropUnavailable(std::move(selected), scenario, options.seed);
                for (const BenchmarkPolicy &p : selected)
                    if (p.name == composed.name)
                        throw InputError("--policies",
                                         "'" + p.name + "' is listed and also given by --allocator/--planner");
                selected.push_back(std::move(composed));
            }
            else if (policyList.empty())
                selected = dropUnavailable(std::move(selected), scenario, options.seed);
            options.localizer = [&scenarioOptions](const World &world) { return scenarioOptions.localizer(world); };
            options.progress = quiet ? nullptr : &std::cerr;
            options.logPath = log;
            options.resume = resume;
            options.experimentProperties.push_back({"estimation TEXT", estimationMode(scenario, scenarioOptions)});
            PolicyBenchmark benchmark(scenario, std::move(selected), options);
            benchmark.run();  // writes the log (checkpoints, then the whole campaign)

            std::ostringstream title;
            title << "### Table I - " << scenario.name << ": " << options.episodes << " episodes, seeds "
                  << options.seed << ".." << options.seed + static_cast<std::uint64_t>(options.episodes - 1);
            if (options.shard.count > 1)
                title << ", shard " << options.shard.index << '/' << options.shard.count;
            const auto names = benchmark.policyNames();
            const std::string text = benchmarkTable(title.str(), names, benchmark.runs(), timing);
            std::cout << text;
            tableFile.write(text);
            if (!plots.empty())
                writeBoxPlots(plots, names, tableRows(names, benchmark.runs(), timing), scenario.name);
            return 0;
        }
    }  // namespace

    FLEET_REGISTER_COMMAND(bench, "bench",
                           "benchmark policies on the same episodes: OMPL log (--log), Table I, box plots (--plots)",
                           benchCommand);
}  // namespace fleet
