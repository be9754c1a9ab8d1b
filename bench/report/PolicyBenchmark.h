#ifndef FLEET_BENCH_REPORT_POLICYBENCHMARK_
#define FLEET_BENCH_REPORT_POLICYBENCHMARK_

#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/Coordinator.h"
#include "core/Localizer.h"
#include "core/Metrics.h"
#include "core/Scenario.h"
#include "core/World.h"

namespace fleet
{
    /** \brief How one (policy, episode) run ended. */
    enum class RunStatus
    {
        Completed,  ///< the episode ran to its end; metrics are valid
        Crashed,    ///< the policy or the episode loop threw (e.g. RuntimeFailure); no metrics
        TimedOut    ///< the wall-clock limit per episode passed; no metrics
    };

    const char *toString(RunStatus s);

    /** \brief One policy of a benchmark: the planner configuration's name in the log and how to build the
        coordinator for one episode's world. */
    struct BenchmarkPolicy
    {
        std::string name;
        std::function<std::unique_ptr<Coordinator>(const World &)> make;
        /** \brief Untyped "key = value" settings written as the configuration's common properties. */
        std::vector<std::pair<std::string, std::string>> settings;
    };

    /** \brief A deterministic slice of the episodes: episode e belongs to shard e mod count. */
    struct Shard
    {
        int index{0};
        int count{1};

        bool contains(int episode) const
        {
            return episode % count == index;
        }
    };

    /** \brief Parses "I/N" with 0 <= I < N; throws InputError naming \e where otherwise. */
    Shard parseShard(const std::string &text, const std::string &where = "--shard");

    struct PolicyBenchmarkOptions
    {
        int episodes{10};             ///< episodes 0..episodes-1 (over all shards)
        std::uint64_t seed{1};        ///< episode e uses seed + e for world, tasks, starts and noise
        Shard shard;                  ///< which episodes this process runs
        double episodeTimeLimit{60};  ///< wall-clock seconds per run before it is recorded as a timeout
        /** \brief Each robot's localizer for a world (empty: steer by the truth). */
        std::function<LocalizerFactory(const World &)> localizer;
        /** \brief Progress lines ("[3/40] greedy seed 2: ...") go here when set. */
        std::ostream *progress{nullptr};
        /** \brief When set, the log is rewritten to this file after every run, so that an abort (a signal, an
            out-of-memory kill) keeps every finished run. */
        std::string logPath;
        /** \brief Keep the runs already recorded in logPath and its journal (a killed campaign) and run only the
            missing (episode, policy) pairs; the log must be of the same campaign (scenario, episodes, seed,
            policies), else InputError. */
        bool resume{false};
        /** \brief Extra typed experiment properties ("name TYPE", value) for the log, identical across shards. */
        std::vector<std::pair<std::string, std::string>> experimentProperties;
    };

    /** \brief The record of one run: which policy, which episode, how it ended, and its metrics. */
    struct BenchmarkRun
    {
        std::string policy;
        int episode{0};
        std::uint64_t seed{0};
        RunStatus status{RunStatus::Completed};
        EpisodeMetrics metrics;  ///< valid only when status == Completed
        double wallTime{0.0};    ///< seconds for building the coordinator and running the episode
        double memory{0.0};      ///< process resident memory (MB) at the end of the run
        std::string error;       ///< what() of the exception of a crashed run
        /** \brief offlineOptimum() of the episode's world (the same for every policy); NaN when not computed. */
        double offlineOptimum{std::numeric_limits<double>::quiet_NaN()};
        /** \brief The expected utility of what the run served: sum of p_j u_j over the tasks whose service
            finished inside their windows (succeeded or failed), the same terms as the offline optimum. */
        double servedExpectedUtility{std::numeric_limits<double>::quiet_NaN()};
        /** \brief sum of p_j u_j over every task of the episode: "every task served", which the offline optimum
            reaches when the windows allow it. */
        double everyTaskExpectedUtility{std::numeric_limits<double>::quiet_NaN()};
        /** \brief servedExpectedUtility / offline optimum of a completed run (expected against expected, so the
            success draws do not enter); NaN without a positive optimum. */
        double fractionOfOptimum() const
        {
            return status == RunStatus::Completed && offlineOptimum > 0 ? servedExpectedUtility / offlineOptimum
                                                                        : std::numeric_limits<double>::quiet_NaN();
        }
    };

    /** \brief One run as the run properties of the benchmark log ("name TYPE" -> value, "" for NULL): time,
        memory, status, solved, episode and seed, every metric of metricTable() (NULL unless the run completed, and
        where an optional metric has no value), all_resolved, offline_optimum and fraction_of_optimum. */
    std::map<std::string, std::string> runProperties(const BenchmarkRun &run);

    /** \brief The inverse of runProperties() for \e policy; keys it does not know are ignored (derived values,
        properties of newer logs). Throws std::logic_error on a value that is not a number. */
    BenchmarkRun runFromProperties(const std::string &policy, const std::map<std::string, std::string> &properties);

    /** \brief Runs read back from policy benchmark logs (several logs: the shards of one campaign). */
    struct BenchmarkLogContents
    {
        std::string experiment;                         ///< experiment name of the first log
        std::map<std::string, std::string> properties;  ///< experiment properties ("name TYPE" -> value) of the first
        std::vector<std::string> versions;              ///< distinct fleet versions (line 1), in order of first log
        std::vector<std::string> incomplete;            ///< logs of campaigns that did not finish
        std::vector<std::string> policies;              ///< planner configurations in order of first appearance
        std::vector<BenchmarkRun> runs;                 ///< in file order
    };

    /** \brief What a log records of the scenario's files, as typed experiment properties: `scenario_file TEXT`
        (the scenario's source), `scenario_hash TEXT` (contentHash() of the file, or of the embedded default's
        text), `map_file TEXT` and `map_hash TEXT` (contentHash() of the map file; "generated" for a generated
        map, whose parameters the scenario hash covers). Throws InputError when a file cannot be read. */
    std::vector<std::pair<std::string, std::string>> scenarioProperties(const Scenario &scenario);

    /** \brief Reads logs written by PolicyBenchmark::writeLog (the OMPL grammar, docs/benchmark-logs.md) back
        into runs, so that the table and plots of a sharded campaign come from its shards' logs. Throws
        InputError naming the file and line on anything else, on logs of different campaigns (another scenario
        or different experiment properties: scenario and map content hashes, episodes, seed, steps, robots,
        tasks, estimation, ...; the file paths themselves may differ) and on a run
        (policy, episode) that appears twice. */
    BenchmarkLogContents readBenchmarkLogs(const std::vector<std::string> &paths);

    /** \brief \e paths grouped into campaigns: logs with the same experiment name and the same experiment
        properties (file paths aside, as readBenchmarkLogs() compares them) share a group; groups and the logs in
        them keep the order of \e paths. Each group can then be read by readBenchmarkLogs(). Throws InputError
        as readBenchmarkLogs() does on a log that cannot be read. */
    std::vector<std::vector<std::string>> groupLogsByCampaign(const std::vector<std::string> &paths);

    /** \brief The benchmark of policies behind `fleet bench` (Table I of the paper): every policy runs
        on the same episodes (episode e is the world built from seed S + e: the same map, tasks, starts and
        noise draws for every policy), one run per (episode, policy), and the runs are written as an OMPL
        benchmark log through ompl::tools::Benchmark's writer, one planner configuration per policy, so that
        `ompl_benchmark_statistics` turns the log into a Planner Arena database. A run that throws or passes the
        wall-clock limit is recorded with status crash or timeout and empty metrics; the other runs are kept. */
    class PolicyBenchmark
    {
    public:
        PolicyBenchmark(Scenario scenario, std::vector<BenchmarkPolicy> policies, PolicyBenchmarkOptions options);

        /** \brief Runs every episode of the shard with every policy (episode-major order). InputError (bad
            scenario, unknown planner) propagates; any other exception of a run is recorded as a crash. With a
            log path, every finished run is appended to the campaign's journal, the log is written after 1, 2,
            4, 8, ... runs (marked incomplete) and once more at the end. */
        void run();

        const std::vector<BenchmarkRun> &runs() const
        {
            return runs_;
        }
        const std::vector<BenchmarkPolicy> &policies() const
        {
            return policies_;
        }
        /** \brief The policy names in the order given. */
        std::vector<std::string> policyNames() const;

        /** \brief Writes the OMPL benchmark log (first line `fleet version X`). */
        void writeLog(std::ostream &out) const;
        /** \brief Writes the log to \e path (whole or not at all); throws InputError when the file cannot be
            written. A log written before every run of the shard is done says so (`complete BOOLEAN = 0` and a
            line in the setup block); once complete, the campaign's journal (docs/bench.md) is removed. */
        void saveLog(const std::string &path) const;

        /** \brief The experiment's name in the log: the scenario's name, blanks replaced by '_' (the converter
            keeps only the last word of the line). */
        std::string experimentName() const;

    private:
        std::map<std::pair<std::string, int>, BenchmarkRun> finishedRuns() const;
        std::size_t plannedRuns() const;
        BenchmarkRun runOne(const BenchmarkPolicy &policy, int episode) const;
        void report(const BenchmarkRun &run, std::size_t done, std::size_t total) const;

        Scenario scenario_;
        std::vector<BenchmarkPolicy> policies_;
        PolicyBenchmarkOptions options_;
        std::vector<BenchmarkRun> runs_;
        double startTime_{0.0};      ///< seconds since the epoch when run() began
        double totalDuration_{0.0};  ///< seconds run() has taken so far
        /** scenarioProperties() of scenario_, read and hashed once, at the first log write (so every checkpoint
            records the files as the campaign first saw them). */
        mutable std::vector<std::pair<std::string, std::string>> scenarioFiles_;
    };
}  // namespace fleet

#endif
