#include "bench/report/PolicyBenchmark.h"

#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include "bench/cli/Output.h"
#include "bench/report/ContentHash.h"
#include "bench/report/FleetBenchmark.h"
#include "bench/report/OfflineOptimum.h"
#include "bench/report/OmplLog.h"
#include "core/Episode.h"
#include "core/Error.h"
#include "core/MetricTable.h"
#include "fleet/Version.h"

namespace fleet
{
    namespace
    {
        namespace ob = ompl::base;
        namespace ot = ompl::tools;

        /** Thrown from the per-step hook when a run passes its wall-clock limit; never escapes the driver. */
        struct EpisodeTimeout
        {
        };

        /** Shortest decimal text that reads back as the same double (so logs are bit-exact and short). */
        std::string real(double v)
        {
            if (!std::isfinite(v))
                return "";  // the converter stores an empty value as NULL
            for (int precision = 15; precision <= 17; ++precision)
            {
                std::ostringstream s;
                s << std::setprecision(precision) << v;
                if (precision == 17 || std::strtod(s.str().c_str(), nullptr) == v)
                    return s.str();
            }
            return "";
        }

        /** A logged REAL: the writer writes finite values only (NULL for the others), so nan or inf is refused. */
        double finiteReal(const std::string &v)
        {
            const double x = std::stod(v);
            if (!std::isfinite(x))
                throw std::invalid_argument("a non-finite value");
            return x;
        }

        int statusCode(RunStatus s)
        {
            switch (s)
            {
                case RunStatus::Completed:
                    return static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION);
                case RunStatus::Crashed:
                    return static_cast<int>(ob::PlannerStatus::CRASH);
                case RunStatus::TimedOut:
                    return static_cast<int>(ob::PlannerStatus::TIMEOUT);
            }
            return static_cast<int>(ob::PlannerStatus::UNKNOWN);
        }

        double secondsSince(std::chrono::steady_clock::time_point t0)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }

        /** The campaign's journal beside its log: one line per finished run, appended as the run ends, so that a
            killed campaign loses no finished run and costs O(1) per run. */
        std::string journalPath(const std::string &log)
        {
            return log + ".journal";
        }

        bool powerOfTwo(std::size_t n)
        {
            return n > 0 && (n & (n - 1)) == 0;
        }

        double processMemoryMb()
        {
            return static_cast<double>(ompl::machine::getProcessMemoryUsage()) / (1024.0 * 1024.0);
        }

        /** The name the built-in scenario reports as its source (core/Scenario.cpp). */
        const char *const kEmbeddedSource = "<embedded default>";

        /** Experiment properties that name files: logs of the same files given by other paths still pool, since
            their content hashes agree. */
        bool namesAFile(const std::string &key)
        {
            return key == "scenario_file TEXT" || key == "map_file TEXT";
        }
    }  // namespace

    std::vector<std::pair<std::string, std::string>> scenarioProperties(const Scenario &scenario)
    {
        const bool embedded = scenario.source == kEmbeddedSource;
        std::vector<std::pair<std::string, std::string>> p;
        p.push_back({"scenario_file TEXT", scenario.source});
        p.push_back({"scenario_hash TEXT",
                     embedded ? contentHash(defaultScenarioText()) : fileContentHash(scenario.source, "scenario")});
        const bool generated = scenario.map.file.empty();
        p.push_back(
            {"map_file TEXT", generated ? "generated (the scenario's warehouse generator)" : scenario.map.file});
        // Never an empty value: the converter cannot read "name TYPE = " with nothing after it.
        p.push_back({"map_hash TEXT", generated ? "generated" : fileContentHash(scenario.map.file, "map")});
        return p;
    }

    const char *toString(RunStatus s)
    {
        switch (s)
        {
            case RunStatus::Completed:
                return "completed";
            case RunStatus::Crashed:
                return "crash";
            case RunStatus::TimedOut:
                return "timeout";
        }
        return "unknown";
    }

    std::map<std::string, std::string> runProperties(const BenchmarkRun &r)
    {
        // Keys are "name TYPE" with letters, digits, spaces and '_' only (the converter's column names).
        std::map<std::string, std::string> p;
        const bool ok = r.status == RunStatus::Completed;
        const EpisodeMetrics &m = r.metrics;
        p["time REAL"] = real(r.wallTime);
        p["memory REAL"] = real(r.memory);
        p["status ENUM"] = std::to_string(statusCode(r.status));
        p["solved BOOLEAN"] = ok ? "1" : "0";
        p["episode INTEGER"] = std::to_string(r.episode);
        p["seed INTEGER"] = std::to_string(r.seed);
        // Metrics are NULL unless the run completed, and NULL where an optional metric has no value.
        for (const MetricDefinition &d : metricTable())
            p[d.logKey()] = !ok || !d.present(m)            ? std::string()
                            : d.type == MetricType::Integer ? std::to_string(m.*d.integer)
                                                            : real(m.*d.real);
        // finish_step is NULL when some task was still open at the last step; all_resolved says so explicitly.
        p["all_resolved BOOLEAN"] = ok ? (m.finishStep >= 0 ? "1" : "0") : "";
        p["offline_optimum REAL"] = real(r.offlineOptimum);
        p["every_task_expected_utility REAL"] = real(r.everyTaskExpectedUtility);
        p["served_expected_utility REAL"] = ok ? real(r.servedExpectedUtility) : std::string();
        p["fraction_of_optimum REAL"] = real(r.fractionOfOptimum());
        return p;
    }

    BenchmarkRun runFromProperties(const std::string &policy, const std::map<std::string, std::string> &properties)
    {
        static const std::map<std::string, const MetricDefinition *> metrics = []
        {
            std::map<std::string, const MetricDefinition *> byKey;
            for (const MetricDefinition &d : metricTable())
            {
                byKey[d.logKey()] = &d;
                if (!d.formerKey.empty())
                    byKey[d.formerLogKey()] = &d;
            }
            return byKey;
        }();
        BenchmarkRun r;
        r.policy = policy;
        for (const MetricDefinition &d : metricTable())
            d.setAbsent(r.metrics);  // a NULL value stays absent
        for (const auto &[key, v] : properties)
        {
            if (v.empty())
                continue;
            if (key == "status ENUM")
            {
                const int code = std::stoi(v);
                r.status = code == static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION) ? RunStatus::Completed
                           : code == static_cast<int>(ob::PlannerStatus::TIMEOUT)      ? RunStatus::TimedOut
                                                                                       : RunStatus::Crashed;
            }
            else if (key == "seed INTEGER")
                r.seed = std::stoull(v);
            else if (key == "episode INTEGER")
                r.episode = std::stoi(v);
            else if (key == "time REAL")
                r.wallTime = finiteReal(v);
            else if (key == "memory REAL")
                r.memory = finiteReal(v);
            else if (key == "offline_optimum REAL")
                r.offlineOptimum = finiteReal(v);
            else if (key == "every_task_expected_utility REAL")
                r.everyTaskExpectedUtility = finiteReal(v);
            else if (key == "served_expected_utility REAL")
                r.servedExpectedUtility = finiteReal(v);
            else if (const auto d = metrics.find(key); d != metrics.end())
                d->second->set(r.metrics, d->second->type == MetricType::Integer ? std::stoi(v) : finiteReal(v));
        }
        return r;
    }

    Shard parseShard(const std::string &text, const std::string &where)
    {
        const auto slash = text.find('/');
        auto digits = [](const std::string &s)
        { return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos; };
        if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1)))
            throw InputError(where, "expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
        Shard s{std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
        if (s.count < 1 || s.index >= s.count)
            throw InputError(where, "shard index must satisfy 0 <= I < N, got '" + text + "'");
        return s;
    }

    PolicyBenchmark::PolicyBenchmark(Scenario scenario, std::vector<BenchmarkPolicy> policies,
                                     PolicyBenchmarkOptions options)
        : scenario_(std::move(scenario)), policies_(std::move(policies)), options_(std::move(options))
    {
        if (options_.episodes < 1)
            throw InputError("--episodes", "must be at least 1, got " + std::to_string(options_.episodes));
        if (policies_.empty())
            throw InputError("--policies", "no policy to benchmark");
        if (!(options_.episodeTimeLimit > 0))
            throw InputError("--episode-time-limit", "must be positive");
        if (options_.shard.count < 1 || options_.shard.index < 0 || options_.shard.index >= options_.shard.count)
            throw InputError("--shard", "shard index must satisfy 0 <= I < N");
        for (std::size_t i = 0; i < policies_.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (policies_[i].name == policies_[j].name)
                    throw InputError("--policies", "policy '" + policies_[i].name + "' is listed twice");
    }

    std::vector<std::string> PolicyBenchmark::policyNames() const
    {
        std::vector<std::string> names;
        for (const auto &p : policies_)
            names.push_back(p.name);
        return names;
    }

    std::string PolicyBenchmark::experimentName() const
    {
        // ompl_benchmark_statistics keeps the last word of the "Experiment NAME" line: no blanks in the name.
        std::string name = scenario_.name.empty() ? "unnamed" : scenario_.name;
        for (char &c : name)
            if (std::isspace(static_cast<unsigned char>(c)))
                c = '_';
        return name;
    }

    BenchmarkRun PolicyBenchmark::runOne(const BenchmarkPolicy &policy, int episode) const
    {
        BenchmarkRun r;
        r.policy = policy.name;
        r.episode = episode;
        r.seed = options_.seed + static_cast<std::uint64_t>(episode);
        // The world is built per run (not shared between policies), so that caches filled by one policy do not
        // speed up the next one's planning time. A world that cannot be built is the scenario's fault:
        // InputError propagates.
        const World world = buildWorld(scenario_, r.seed);
        if (const auto optimum = offlineOptimum(world))
            r.offlineOptimum = *optimum;
        r.everyTaskExpectedUtility = 0.0;
        for (const Task &task : world.tasks)
            r.everyTaskExpectedUtility += task.success * task.utility;
        const auto t0 = std::chrono::steady_clock::now();
        const double limit = options_.episodeTimeLimit;
        try
        {
            std::unique_ptr<Coordinator> coordinator = policy.make(world);
            EpisodeOptions episodeOptions;
            if (options_.localizer)
                episodeOptions.localizer = options_.localizer(world);
            episodeOptions.record = false;
            // The episode loop calls the trace hook for every robot at every step: the cooperative point where
            // the wall-clock limit is checked (a single planning call is not interrupted).
            episodeOptions.trace = [t0, limit](const TraceRow &)
            {
                if (secondsSince(t0) > limit)
                    throw EpisodeTimeout{};
            };
            const EpisodeResult result = runEpisode(world, *coordinator, episodeOptions);
            r.metrics = result.metrics;
            r.servedExpectedUtility = 0.0;
            for (std::size_t j = 0; j < world.tasks.size(); ++j)
                if (result.taskStatus[j] == TaskStatus::Succeeded || result.taskStatus[j] == TaskStatus::Failed)
                    r.servedExpectedUtility += world.tasks[j].success * world.tasks[j].utility;
            r.status = secondsSince(t0) > limit ? RunStatus::TimedOut : RunStatus::Completed;
        }
        catch (const EpisodeTimeout &)
        {
            r.status = RunStatus::TimedOut;
        }
        catch (const InputError &)
        {
            throw;
        }
        catch (const std::exception &e)
        {
            r.status = RunStatus::Crashed;
            r.error = e.what();
        }
        if (r.status != RunStatus::Completed)
            r.metrics = EpisodeMetrics{};
        r.wallTime = secondsSince(t0);
        r.memory = processMemoryMb();
        return r;
    }

    void PolicyBenchmark::report(const BenchmarkRun &r, std::size_t done, std::size_t total) const
    {
        if (!options_.progress)
            return;
        std::ostream &out = *options_.progress;
        out << '[' << done << '/' << total << "] " << r.policy << " seed " << r.seed << ": ";
        if (r.status == RunStatus::Completed)
        {
            const EpisodeMetrics &m = r.metrics;
            out << m.tasksCompleted << " tasks, utility " << std::fixed << std::setprecision(1) << m.totalUtility
                << ", distance " << m.distance << ", collisions " << m.collisionEvents << '/' << m.collisionSteps
                << ", " << std::setprecision(2) << r.wallTime << " s";
        }
        else
            out << toString(r.status) << " after " << std::fixed << std::setprecision(2) << r.wallTime << " s"
                << (r.error.empty() ? "" : ": " + r.error);
        out.unsetf(std::ios::floatfield);
        out << std::endl;
    }

    std::size_t PolicyBenchmark::plannedRuns() const
    {
        std::size_t episodes = 0;
        for (int e = 0; e < options_.episodes; ++e)
            episodes += options_.shard.contains(e) ? 1 : 0;
        return episodes * policies_.size();
    }

    std::map<std::pair<std::string, int>, BenchmarkRun> PolicyBenchmark::finishedRuns() const
    {
        std::map<std::pair<std::string, int>, BenchmarkRun> done;
        const std::string &log = options_.logPath;
        std::ifstream probe(log);
        if (probe)
        {
            const BenchmarkLogContents contents = readBenchmarkLogs({log});
            if (contents.experiment != experimentName())
                throw InputError(
                    log, "--resume: a log of scenario '" + contents.experiment + "', not '" + experimentName() + "'");
            for (const auto &[key, value] :
                 std::map<std::string, std::string>{{"episodes INTEGER", std::to_string(options_.episodes)},
                                                    {"base_seed INTEGER", std::to_string(options_.seed)}})
                if (contents.properties.count(key) && contents.properties.at(key) != value)
                    throw InputError(log, "--resume: the log has " + key.substr(0, key.find(' ')) + " = " +
                                              contents.properties.at(key) + ", this campaign " + value);
            for (const BenchmarkRun &r : contents.runs)
                done[{r.policy, r.episode}] = r;
        }
        std::ifstream journal(journalPath(log));
        std::string line;
        for (int number = 1; std::getline(journal, line); ++number)
        {
            std::istringstream fields(line);
            std::string tag, policy, item;
            std::getline(fields, tag, '\t');
            std::getline(fields, policy, '\t');
            std::map<std::string, std::string> properties;
            while (std::getline(fields, item, '\t'))
            {
                const auto eq = item.find('=');
                if (eq == std::string::npos)
                    throw InputError(journalPath(log) + ":" + std::to_string(number), "not a journal line");
                properties[item.substr(0, eq)] = item.substr(eq + 1);
            }
            if (tag != "run" || policy.empty())
                throw InputError(journalPath(log) + ":" + std::to_string(number), "not a journal line");
            try
            {
                const BenchmarkRun r = runFromProperties(policy, properties);
                done[{r.policy, r.episode}] = r;
            }
            catch (const std::logic_error &)
            {
                throw InputError(journalPath(log) + ":" + std::to_string(number), "bad value in a journal line");
            }
        }
        for (const auto &entry : done)
        {
            const bool known = std::any_of(policies_.begin(), policies_.end(),
                                           [&](const BenchmarkPolicy &p) { return p.name == entry.first.first; });
            if (!known)
                throw InputError(log, "--resume: the log holds runs of policy '" + entry.first.first +
                                          "', which this campaign does not run (--policies)");
        }
        return done;
    }

    void PolicyBenchmark::run()
    {
        runs_.clear();
        startTime_ = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
        const auto t0 = std::chrono::steady_clock::now();
        const auto finished = options_.resume ? finishedRuns() : std::map<std::pair<std::string, int>, BenchmarkRun>{};
        std::ofstream journal;
        if (!options_.logPath.empty())
        {
            journal.open(journalPath(options_.logPath), options_.resume ? std::ios::app : std::ios::trunc);
            if (!journal)
                throw InputError(journalPath(options_.logPath), "cannot open the campaign journal for writing");
        }
        std::vector<int> episodes;
        for (int e = 0; e < options_.episodes; ++e)
            if (options_.shard.contains(e))
                episodes.push_back(e);
        const std::size_t total = episodes.size() * policies_.size();
        for (int e : episodes)
            for (const BenchmarkPolicy &policy : policies_)
            {
                const auto done = finished.find({policy.name, e});
                if (done != finished.end())
                {
                    runs_.push_back(done->second);
                    continue;
                }
                runs_.push_back(runOne(policy, e));
                totalDuration_ = secondsSince(t0);
                report(runs_.back(), runs_.size(), total);
                if (!journal.is_open())
                    continue;
                journal << "run\t" << policy.name;
                for (const auto &[key, value] : runProperties(runs_.back()))
                    journal << '\t' << key << '=' << value;
                journal << '\n' << std::flush;
                if (!journal)
                    throw InputError(journalPath(options_.logPath), "writing the campaign journal failed");
                // Checkpoints at 1, 2, 4, 8, ... runs keep a readable log at a linear total cost.
                if (powerOfTwo(runs_.size()) && runs_.size() < total)
                    saveLog(options_.logPath);
            }
        totalDuration_ = secondsSince(t0);
        if (!options_.logPath.empty())
            saveLog(options_.logPath);
    }

    void PolicyBenchmark::writeLog(std::ostream &out) const
    {
        FleetBenchmarkLog log(experimentName());
        auto &exp = log.experiment();
        int shardEpisodes = 0;
        for (int e = 0; e < options_.episodes; ++e)
            shardEpisodes += options_.shard.contains(e) ? 1 : 0;
        exp.maxTime = options_.episodeTimeLimit;
        exp.maxMem = 0.0;  // no memory limit is enforced
        exp.runCount = static_cast<unsigned int>(shardEpisodes);
        exp.startTime = ompl::time::point(
            std::chrono::duration_cast<ompl::time::point::duration>(std::chrono::duration<double>(startTime_)));
        exp.totalDuration = totalDuration_;
        exp.seed = static_cast<std::uint_fast32_t>(options_.seed);
        exp.host = ompl::machine::getHostname();
        exp.cpuInfo = ompl::machine::getCPUInfo();
        std::ostringstream setup;
        if (scenarioFiles_.empty())
            scenarioFiles_ = scenarioProperties(scenario_);
        const auto &files = scenarioFiles_;
        setup << "fleet " << FLEET_VERSION_FULL << " policy benchmark"
              << (FLEET_COMMIT_KNOWN ? "" : " (built outside a git checkout: commit unknown)") << "\n"
              << "scenario " << scenario_.name << " (" << scenario_.source << ", " << files[1].second << ")\n"
              << "map " << files[2].second << (files[3].second.empty() ? "" : " (" + files[3].second + ")") << "\n"
              << "episodes 0.." << options_.episodes - 1 << ", seeds " << options_.seed << ".."
              << options_.seed + static_cast<std::uint64_t>(options_.episodes - 1) << "\n"
              << "shard " << options_.shard.index << '/' << options_.shard.count << " (episode e in shard e mod "
              << options_.shard.count << ")\n";
        const bool complete = runs_.size() == plannedRuns();
        if (!complete)
            setup << "INCOMPLETE: " << runs_.size() << " of " << plannedRuns()
                  << " runs recorded; fleet bench with the same options and --resume finishes it\n";
        exp.setupInfo = setup.str();
        exp.parameters["complete BOOLEAN"] = complete ? "1" : "0";
        exp.parameters["episodes INTEGER"] = std::to_string(options_.episodes);
        exp.parameters["base_seed INTEGER"] = std::to_string(options_.seed);
        exp.parameters["robots INTEGER"] = std::to_string(
            scenario_.robotStarts.empty() ? scenario_.robotCount : static_cast<int>(scenario_.robotStarts.size()));
        exp.parameters["tasks INTEGER"] = std::to_string(
            scenario_.tasks.empty() ? scenario_.taskGenerator.count : static_cast<int>(scenario_.tasks.size()));
        exp.parameters["max_steps INTEGER"] = std::to_string(scenario_.maxSteps);
        exp.parameters["dt REAL"] = real(scenario_.dt);
        for (const auto &p : files)
            exp.parameters[p.first] = p.second;
        for (const auto &p : options_.experimentProperties)
            exp.parameters[p.first] = p.second;
        for (const BenchmarkPolicy &policy : policies_)
        {
            ot::Benchmark::PlannerExperiment pe;
            pe.name = policy.name;
            pe.common["policy"] = policy.name;
            for (const auto &s : policy.settings)
                pe.common[s.first] = s.second;
            for (const BenchmarkRun &r : runs_)
                if (r.policy == policy.name)
                    pe.runs.push_back(runProperties(r));
            exp.planners.push_back(std::move(pe));
        }
        if (!log.saveResultsToStream(out))
            throw RuntimeFailure("the OMPL benchmark writer refused the log");
    }

    void PolicyBenchmark::saveLog(const std::string &path) const
    {
        std::ostringstream text;
        writeLog(text);
        cli::OutputFile(path, "--log").write(text.str());
        if (runs_.size() == plannedRuns())
            std::remove(journalPath(path).c_str());
    }
}  // namespace fleet

namespace fleet
{
    std::vector<std::vector<std::string>> groupLogsByCampaign(const std::vector<std::string> &paths)
    {
        std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // campaign key, its logs
        for (const std::string &path : paths)
        {
            const BenchmarkLogContents one = readBenchmarkLogs({path});
            std::string key = one.experiment;
            for (const auto &[name, value] : one.properties)
                if (!namesAFile(name))
                    key += '\n' + name + '=' + value;
            const auto group =
                std::find_if(groups.begin(), groups.end(), [&](const auto &g) { return g.first == key; });
            if (group == groups.end())
                groups.push_back({key, {path}});
            else
                group->second.push_back(path);
        }
        std::vector<std::vector<std::string>> out;
        for (auto &g : groups)
            out.push_back(std::move(g.second));
        return out;
    }

    BenchmarkLogContents readBenchmarkLogs(const std::vector<std::string> &paths)
    {
        BenchmarkLogContents contents;
        std::set<std::pair<std::string, int>> seen;
        for (const std::string &path : paths)
        {
            const OmplLog log = readOmplLog(path);
            if (std::find(contents.versions.begin(), contents.versions.end(), log.version) == contents.versions.end())
                contents.versions.push_back(log.version);
            const std::string &name = log.experiment;
            const bool first = path == paths.front();
            if (first)
                contents.experiment = name;
            else if (name != contents.experiment)
                log.fail(log.experimentLine, "a log of scenario '" + name + "', not '" + contents.experiment + "' as " +
                                                 paths.front() + ": logs of different campaigns are not pooled");
            std::map<std::string, std::string> properties = log.properties;
            if (properties.count("complete BOOLEAN") && properties.at("complete BOOLEAN") == "0")
                contents.incomplete.push_back(path);
            properties.erase("complete BOOLEAN");
            if (first)
                contents.properties = properties;
            else
                for (const auto &[key, value] : properties)
                    if (!namesAFile(key) && (!contents.properties.count(key) || contents.properties.at(key) != value))
                        log.fail(log.propertyLines.at(key),
                                 "experiment property " + key.substr(0, key.find(' ')) + " = " + value +
                                     " differs from " + paths.front() + " (" +
                                     (contents.properties.count(key) ? contents.properties.at(key) : "absent") +
                                     "): logs of different campaigns are not pooled");
            if (!first)
                for (const auto &[key, value] : contents.properties)
                    if (!properties.count(key))
                        log.fail(log.experimentLine + 1,
                                 "experiment property " + key.substr(0, key.find(' ')) + " = " + value + " of " +
                                     paths.front() + " is absent here: logs of different campaigns are not pooled");
            for (const OmplLogPlanner &planner : log.planners)
            {
                const std::string &policy = planner.name;
                if (std::find(contents.policies.begin(), contents.policies.end(), policy) == contents.policies.end())
                    contents.policies.push_back(policy);
                for (std::size_t i = 0; i < planner.runs.size(); ++i)
                {
                    BenchmarkRun run;
                    try
                    {
                        run = runFromProperties(policy, planner.runs[i]);
                    }
                    catch (const std::logic_error &)
                    {
                        log.fail(planner.runLines[i], "bad value in a run line");
                    }
                    if (!seen.insert({run.policy, run.episode}).second)
                        log.fail(planner.runLines[i], "the run of " + run.policy + " on episode " +
                                                          std::to_string(run.episode) +
                                                          " is already in the logs read (a log given twice, or "
                                                          "overlapping shards)");
                    contents.runs.push_back(run);
                }
            }
        }
        return contents;
    }
}  // namespace fleet
