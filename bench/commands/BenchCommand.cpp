// `fleet bench`: every policy on the same episodes through OMPL's benchmark log, Table I as Markdown, box plots
// (paper Table I).
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "allocation/policies/CoordinatedPresets.h"
#include "allocation/policies/Policy.h"
#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/ComponentOptions.h"
#include "bench/cli/Parse.h"
#include "bench/cli/ScenarioOptions.h"
#include "bench/report/BoxPlot.h"
#include "bench/report/ScalePlot.h"
#include "bench/report/PolicyBenchmark.h"
#include "bench/report/Table.h"
#include "core/Error.h"
#include "core/MetricTable.h"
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

        /** `--from-logs`: Table I and box plots of runs already recorded (the merged shards of a campaign); with
            \e separate, one table per campaign among the logs (and box plots in one sub-folder of \e plots each). */
        int tableFromLogs(const std::vector<std::string> &logs, const cli::OutputFile &table, const std::string &plots,
                          bool timing, bool separate)
        {
            const auto groups = separate ? groupLogsByCampaign(logs) : std::vector<std::vector<std::string>>{logs};
            std::string text;
            for (std::size_t g = 0; g < groups.size(); ++g)
            {
                const BenchmarkLogContents contents = readBenchmarkLogs(groups[g]);
                for (const std::string &log : contents.incomplete)
                    std::cerr << "fleet bench: " << log
                              << " is the log of a campaign that did not finish (fleet bench --resume finishes it)\n";
                if (contents.versions.size() > 1)
                    std::cerr << "fleet bench: the logs were written by different fleet builds ("
                              << contents.versions.front() << ", " << contents.versions.back()
                              << (contents.versions.size() > 2 ? ", ..." : "") << ")\n";
                std::ostringstream title;
                title << (g > 0 ? "\n" : "") << "### Table I - " << contents.experiment << ": " << contents.runs.size()
                      << " runs from " << groups[g].size() << (groups[g].size() == 1 ? " log" : " logs");
                if (groups.size() > 1)
                    title << " (campaign " << g + 1 << " of " << groups.size() << ")";
                text += benchmarkTable(title.str(), contents.policies, contents.runs, timing);
                if (!plots.empty())
                    writeBoxPlots(groups.size() > 1 ? plots + "/campaign" + std::to_string(g + 1) : plots,
                                  contents.policies, tableRows(contents.policies, contents.runs, timing),
                                  contents.experiment);
            }
            std::cout << text;
            table.write(text);
            return 0;
        }

        /** The log of the campaign with \e robots robots when --robots lists several: FILE.log -> FILE-robots-N.log. */
        std::string campaignLog(const std::string &log, int robots, bool several)
        {
            if (log.empty() || !several)
                return log;
            const auto slash = log.find_last_of('/');
            const auto dot = log.find_last_of('.');
            const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
            const std::string tag = "-robots-" + std::to_string(robots);
            return ext ? log.substr(0, dot) + tag + log.substr(dot) : log + tag;
        }

        /** The metrics of the scale table (`--robots`): throughput, both kinds of contact, tasks left open, and with
            --timing the planning time per event and the real-time factor. */
        const std::vector<std::string> &scaleKeys(bool timing)
        {
            static const std::vector<std::string> reproducible{"throughput_per_minute", "collision_events",
                                                               "collision_steps", "obstacle_contacts",
                                                               "open_tasks_at_end"};
            static const std::vector<std::string> all = []
            {
                std::vector<std::string> k = reproducible;
                k.insert(k.end(), {"planning_time_p95", "planning_time_max", "realtime_factor"});
                return k;
            }();
            return timing ? all : reproducible;
        }

        /** Per policy, the completed and total runs and the mean of each scale metric over the completed runs
            (NaN when none completed). */
        struct ScaleMeans
        {
            int completed{0}, total{0};
            std::vector<double> means;
        };

        std::vector<ScaleMeans> scaleMeans(const std::vector<std::string> &policies,
                                           const std::vector<BenchmarkRun> &runs, bool timing)
        {
            std::vector<ScaleMeans> out;
            for (const std::string &policy : policies)
            {
                ScaleMeans m;
                m.means.assign(scaleKeys(timing).size(), 0.0);
                for (const BenchmarkRun &r : runs)
                {
                    if (r.policy != policy)
                        continue;
                    ++m.total;
                    if (r.status != RunStatus::Completed)
                        continue;
                    ++m.completed;
                    for (std::size_t k = 0; k < m.means.size(); ++k)
                        m.means[k] += findMetric(scaleKeys(timing)[k])->value(r.metrics);
                }
                for (double &v : m.means)
                    v = m.completed > 0 ? v / m.completed : std::numeric_limits<double>::quiet_NaN();
                out.push_back(std::move(m));
            }
            return out;
        }

        /** One row per (robot count, policy) of the scale table. */
        void appendScaleRows(std::ostringstream &out, int robots, const std::vector<std::string> &policies,
                             const std::vector<ScaleMeans> &means, bool timing)
        {
            for (std::size_t p = 0; p < policies.size(); ++p)
            {
                const ScaleMeans &m = means[p];
                out << "| " << robots << " | " << policies[p] << " | " << m.completed << "/" << m.total;
                for (std::size_t k = 0; k < m.means.size(); ++k)
                {
                    const MetricDefinition &d = *findMetric(scaleKeys(timing)[k]);
                    out << " | ";
                    if (m.completed == 0)
                        out << "-";
                    else
                        out << std::fixed << std::setprecision(d.type == MetricType::Integer ? 2 : d.tableDecimals)
                            << m.means[k];
                }
                out << " |\n";
            }
        }

        std::string scaleHeader(const std::string &scenario, bool timing)
        {
            std::ostringstream out;
            out << "### Scale - " << scenario
                << ": mean per episode over the completed runs\n\n| Robots | Policy | Runs";
            for (const std::string &key : scaleKeys(timing))
                out << " | " << findMetric(key)->tableLabel;
            out << " |\n| ---";
            for (std::size_t k = 0; k < scaleKeys(timing).size() + 2; ++k)
                out << " | ---";
            out << " |\n";
            return out.str();
        }

        /** One campaign: the policies on the episodes of \e scenario; prints and returns its Table I (box plots
            into \e plots when set), and hands back the runs and policy names. */
        std::string runCampaign(const Scenario &scenario, const cli::ScenarioOptions &scenarioOptions,
                                const std::string &policyList, const cli::PolicyComponentOptions &components,
                                const PolicyOptions &policyOptions, PolicyBenchmarkOptions options, bool timing,
                                bool quiet, const std::string &plots, std::vector<BenchmarkRun> &runs,
                                std::vector<std::string> &names)
        {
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
            options.experimentProperties.push_back({"estimation TEXT", estimationMode(scenario, scenarioOptions)});
            PolicyBenchmark benchmark(scenario, std::move(selected), options);
            benchmark.run();  // writes the log (checkpoints, then the whole campaign)

            std::ostringstream title;
            title << "### Table I - " << scenario.name;
            if (scenarioOptions.robots > 0)
                title << ", " << scenario.robotCount << " robots";
            title << ": " << options.episodes << " episodes, seeds " << options.seed << ".."
                  << options.seed + static_cast<std::uint64_t>(options.episodes - 1);
            if (options.shard.count > 1)
                title << ", shard " << options.shard.index << '/' << options.shard.count;
            names = benchmark.policyNames();
            runs = benchmark.runs();
            const std::string text = benchmarkTable(title.str(), names, runs, timing);
            std::cout << text;
            if (!plots.empty())
                writeBoxPlots(plots, names, tableRows(names, runs, timing), scenario.name);
            return text;
        }

        int benchCommand(const std::vector<std::string> &args)
        {
            CLI::App app("Benchmark policies on the same episodes: OMPL benchmark log, Table I, box plots.",
                         "fleet bench");
            cli::ScenarioOptions scenarioOptions;
            scenarioOptions.robotList = true;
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
            bool separate = false;
            app.add_flag("--separate-campaigns", separate,
                         "with --from-logs: logs of different campaigns (scenario, map, settings) are not refused "
                         "but tabled apart, one Table I each");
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
                return tableFromLogs(fromLogs, tableFile, plots, timing, separate);
            }
            if (separate)
                throw InputError("--separate-campaigns", "applies only with --from-logs");
            if (options.episodes < 1 || options.episodes > cli::kMaxEpisodes)
                throw InputError("--episodes", "must be in [1, " + std::to_string(cli::kMaxEpisodes) + "], got " +
                                                   std::to_string(options.episodes));
            options.shard = parseShard(shard);
            options.resume = resume;
            if (!(options.episodeTimeLimit >= 1e-6 && options.episodeTimeLimit <= 1e6))
                throw InputError("--episode-time-limit", "must be a number of seconds in [1e-6, 1e6]");

            const std::vector<int> robotCounts =
                scenarioOptions.robotCounts.empty() ? std::vector<int>{0} : scenarioOptions.robotCounts;

            plugins.load();
            const PolicyOptions policyOptions = components.parse();
            // With several counts, each campaign's box plots go to PLOTS/robots-N and the scale charts (one per scale
            // metric, robots along x) to PLOTS.
            const bool several = robotCounts.size() > 1;
            std::ostringstream tables, scale;
            std::vector<std::string> names;
            std::vector<ScaleSeries> series;
            std::vector<std::string> seriesPolicies;
            std::size_t countIndex = 0;  // robot counts charted so far
            std::string scenarioName;
            for (const int robots : robotCounts)
            {
                scenarioOptions.robots = robots;
                const Scenario scenario = scenarioOptions.load();
                scenarioName = scenario.name;
                if (scale.tellp() == 0 && robots > 0)
                    scale << scaleHeader(scenario.name, timing);
                options.logPath = campaignLog(log, robots, several);
                std::vector<BenchmarkRun> runs;
                const std::string boxPlots =
                    plots.empty() || !several ? plots : plots + "/robots-" + std::to_string(robots);
                tables << runCampaign(scenario, scenarioOptions, policyList, components, policyOptions, options, timing,
                                      quiet, boxPlots, runs, names);
                if (robots == 0)
                    continue;
                const std::vector<ScaleMeans> means = scaleMeans(names, runs, timing);
                appendScaleRows(scale, robots, names, means, timing);
                // The charts' lines by policy name (a policy may be left out at some counts: a gap there).
                if (series.empty())
                    for (const std::string &key : scaleKeys(timing))
                        series.push_back({findMetric(key)->tableLabel, key, {}});
                for (std::size_t p = 0; p < names.size(); ++p)
                {
                    auto it = std::find(seriesPolicies.begin(), seriesPolicies.end(), names[p]);
                    const auto line = static_cast<std::size_t>(it - seriesPolicies.begin());
                    if (it == seriesPolicies.end())
                        seriesPolicies.push_back(names[p]);
                    for (std::size_t k = 0; k < series.size(); ++k)
                    {
                        series[k].perPolicy.resize(seriesPolicies.size());
                        series[k].perPolicy[line].resize(countIndex, std::numeric_limits<double>::quiet_NaN());
                        series[k].perPolicy[line].push_back(means[p].means[k]);
                    }
                }
                ++countIndex;
            }
            if (several && !plots.empty())
                writeScalePlots(plots, robotCounts, seriesPolicies, series, scenarioName);
            if (scale.tellp() > 0)
            {
                scale << "\nThroughput in tasks completed per simulated minute; contacts per episode";
                if (timing)
                    scale
                        << "; planning time per replanning event (wall clock); real-time factor = simulated s / wall s";
                scale << ".\n";
                tables << '\n' << scale.str();
                std::cout << '\n' << scale.str();
            }
            tableFile.write(tables.str());
            return 0;
        }

    }  // namespace

    FLEET_REGISTER_COMMAND(bench, "bench",
                           "benchmark policies on the same episodes: OMPL log (--log), Table I, box plots (--plots)",
                           benchCommand);
}  // namespace fleet
