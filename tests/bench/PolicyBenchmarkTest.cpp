// The benchmark of policies: the log follows OMPL's grammar and converts with ompl_benchmark_statistics into a
// runs table with every property; shards merge into the runs of one process; crashing and timed-out runs are
// recorded without losing the others; the same seed gives the same log apart from wall-clock fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "allocation/policies/Policy.h"
#include "bench/report/PolicyBenchmark.h"
#include "core/Error.h"
#include "core/MetricTable.h"
#include "fleet/Version.h"
#include "tests/bench/BenchTestSupport.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet;

    /** The default scenario, shortened so that a test episode takes a fraction of a second. */
    Scenario smallScenario()
    {
        Scenario sc = defaultScenario();
        sc.maxSteps = 300;
        return sc;
    }

    BenchmarkPolicy registered(const std::string &name)
    {
        return {name, [name](const World &w) { return makePolicy(name, w); }, {}};
    }

    /** Greedy, except that planning throws for one episode seed: a run that crashes. */
    class ThrowingCoordinator : public Coordinator
    {
    public:
        ThrowingCoordinator(const World &w, std::uint64_t badSeed)
            : inner_(makePolicy("greedy", w)), bad_(w.seed == badSeed)
        {
        }
        std::string name() const override
        {
            return "throwing";
        }
        void reset(const World &world) override
        {
            inner_->reset(world);
        }
        std::vector<std::optional<RobotPlan>> plan(const Snapshot &s) override
        {
            if (bad_ && s.step > 0)
                throw RuntimeFailure("test failure injected at step " + std::to_string(s.step));
            return inner_->plan(s);
        }

    private:
        std::unique_ptr<Coordinator> inner_;
        bool bad_;
    };

    /** Greedy, except that its first plan of one episode takes longer than the test's time limit. */
    class SlowCoordinator : public ThrowingCoordinator
    {
    public:
        SlowCoordinator(const World &w, std::uint64_t slowSeed)
            : ThrowingCoordinator(w, ~0ull), slow_(w.seed == slowSeed)
        {
        }
        std::vector<std::optional<RobotPlan>> plan(const Snapshot &s) override
        {
            if (slow_ && s.step == 0)
                std::this_thread::sleep_for(std::chrono::milliseconds(3000));
            return ThrowingCoordinator::plan(s);
        }

    private:
        bool slow_;
    };

    PolicyBenchmarkOptions options(int episodes, std::uint64_t seed, Shard shard = {})
    {
        PolicyBenchmarkOptions o;
        o.episodes = episodes;
        o.seed = seed;
        o.shard = shard;
        return o;
    }

    /** Columns of the runs table, by name. */
    std::set<std::string> runColumns(const std::string &db)
    {
        std::set<std::string> names;
        for (const std::string &row : test::query(db, "SELECT name FROM pragma_table_info('runs')"))
            names.insert(row);
        return names;
    }

    /** Whether a column ("planning_time") or log key ("planning_time REAL") is a wall-clock metric. */
    bool isWallClock(const std::string &column)
    {
        const fleet::MetricDefinition *d = fleet::findMetric(column.substr(0, column.find(' ')));
        return d && !d->reproducible;
    }

    /** The runs of a database as sorted CSV lines: planner name, then every column that is not wall-clock or an
        id (ids differ between one database and a merge of several). */
    std::vector<std::string> reproducibleRuns(const std::string &db)
    {
        std::string columns = "p.name";
        for (const std::string &c : runColumns(db))
            if (c != "id" && c != "experimentid" && c != "plannerid" && c != "time" && c != "memory" && !isWallClock(c))
                columns += ", r." + c;
        auto rows =
            test::query(db, "SELECT " + columns +
                                " FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY p.name, r.seed");
        return rows;
    }
}  // namespace

TEST(PolicyBenchmark, LogParsesAndConvertsIntoRunsWithEveryProperty)
{
    const std::string dir = test::tempDir("bench-log");
    PolicyBenchmark bench(smallScenario(), {registered("greedy"), registered("scoba-cbs")}, options(2, 5));
    bench.run();
    ASSERT_EQ(bench.runs().size(), 4u);
    const std::string log = dir + "/bench.log";
    bench.saveLog(log);

    const test::ParsedLog parsed = test::parseLog(log);
    EXPECT_EQ(parsed.firstLine, std::string("fleet version ") + FLEET_VERSION_FULL);
    EXPECT_EQ(parsed.experiment, "default-warehouse");
    ASSERT_EQ(parsed.planners.size(), 2u);
    EXPECT_EQ(parsed.planners[0].name, "greedy");
    EXPECT_EQ(parsed.planners[1].name, "scoba-cbs");
    for (const auto &p : parsed.planners)
        ASSERT_EQ(p.runs.size(), 2u);

    const std::string db = dir + "/bench.db";
    ASSERT_EQ(test::convertLogs({log}, db), 0) << "see " << db << ".out";
    const auto columns = runColumns(db);
    for (const char *c : {"time", "memory", "status", "solved", "seed", "tasks_completed", "total_utility", "distance",
                          "collision_events", "collision_steps", "utility_per_distance", "utility_per_step", "steps",
                          "finish_step", "planning_time", "deadline_misses", "position_rmse"})
        EXPECT_TRUE(columns.count(c)) << "runs has no column " << c;
    const auto types = test::query(db,
                                   "SELECT name, type FROM pragma_table_info('runs') WHERE name IN "
                                   "('tasks_completed', 'total_utility', 'status') ORDER BY name");
    EXPECT_EQ(types, (std::vector<std::string>{"status,ENUM", "tasks_completed,INTEGER", "total_utility,REAL"}));
    EXPECT_EQ(test::query(db, "SELECT version, name, runcount FROM experiments"),
              (std::vector<std::string>{std::string("\"fleet ") + FLEET_VERSION_FULL + "\",default-warehouse,2"}));

    // Every run of the database against the driver's record of it: the converter read what was measured.
    const auto rows = test::query(db,
                                  "SELECT p.name, r.seed, r.status, r.tasks_completed, r.total_utility, "
                                  "r.collision_steps, r.steps FROM runs r JOIN plannerConfigs p ON p.id = "
                                  "r.plannerid");
    ASSERT_EQ(rows.size(), 4u);
    for (const BenchmarkRun &r : bench.runs())
    {
        ASSERT_EQ(r.status, RunStatus::Completed) << r.policy << " " << r.error;
        const std::string key = r.policy + "," + std::to_string(r.seed) + ",";
        const auto row =
            std::find_if(rows.begin(), rows.end(), [&](const std::string &x) { return x.rfind(key, 0) == 0; });
        ASSERT_NE(row, rows.end()) << key;
        std::istringstream in(row->substr(key.size()));
        std::string status, tasks, utility, collisions, steps;
        std::getline(in, status, ',');
        std::getline(in, tasks, ',');
        std::getline(in, utility, ',');
        std::getline(in, collisions, ',');
        std::getline(in, steps, ',');
        EXPECT_EQ(status, "6");  // EXACT_SOLUTION in OMPL's status enum
        EXPECT_EQ(std::stoi(tasks), r.metrics.tasksCompleted);
        EXPECT_NEAR(std::stod(utility), r.metrics.totalUtility, 1e-9 * (1 + r.metrics.totalUtility));
        EXPECT_EQ(std::stoi(collisions), r.metrics.collisionSteps);
        EXPECT_EQ(std::stoi(steps), r.metrics.steps);
    }
    // Same seeds for both policies: episode e is seed 5 + e for everyone.
    EXPECT_EQ(test::query(db, "SELECT DISTINCT seed FROM runs ORDER BY seed"), (std::vector<std::string>{"5", "6"}));
}

TEST(PolicyBenchmark, ShardLogsMergeIntoTheRunsOfOneProcess)
{
    const std::string dir = test::tempDir("bench-shards");
    const std::vector<BenchmarkPolicy> policies = {registered("greedy"), registered("scoba-ratio-cbs")};
    PolicyBenchmark whole(smallScenario(), policies, options(5, 11));
    whole.run();
    whole.saveLog(dir + "/whole.log");
    std::vector<std::string> shardLogs;
    std::size_t shardRuns = 0;
    for (int i = 0; i < 3; ++i)
    {
        PolicyBenchmark shard(smallScenario(), policies, options(5, 11, {i, 3}));
        shard.run();
        for (const BenchmarkRun &r : shard.runs())
            EXPECT_EQ(r.episode % 3, i);
        shardRuns += shard.runs().size();
        shardLogs.push_back(dir + "/shard" + std::to_string(i) + ".log");
        shard.saveLog(shardLogs.back());
    }
    EXPECT_EQ(shardRuns, whole.runs().size());
    ASSERT_EQ(test::convertLogs({dir + "/whole.log"}, dir + "/whole.db"), 0);
    ASSERT_EQ(test::convertLogs(shardLogs, dir + "/merged.db"), 0);
    const auto one = reproducibleRuns(dir + "/whole.db"), merged = reproducibleRuns(dir + "/merged.db");
    ASSERT_EQ(one.size(), 10u);
    EXPECT_EQ(one, merged);
    // The shards share planner configurations (same name and settings), so Planner Arena sees two planners.
    EXPECT_EQ(test::query(dir + "/merged.db", "SELECT name FROM plannerConfigs ORDER BY name"),
              (std::vector<std::string>{"greedy", "scoba-ratio-cbs"}));
    EXPECT_EQ(test::query(dir + "/merged.db", "SELECT COUNT(*) FROM experiments"), (std::vector<std::string>{"3"}));
}

TEST(PolicyBenchmark, CrashIsRecordedWithoutLosingOtherRuns)
{
    const std::string dir = test::tempDir("bench-crash");
    const std::uint64_t seed = 20;
    std::vector<BenchmarkPolicy> policies = {
        registered("greedy"),
        {"throwing", [seed](const World &w) { return std::make_unique<ThrowingCoordinator>(w, seed + 1); }, {}},
    };
    PolicyBenchmarkOptions o = options(3, seed);
    o.logPath = dir + "/incremental.log";
    PolicyBenchmark bench(smallScenario(), policies, o);
    bench.run();
    ASSERT_EQ(bench.runs().size(), 6u);
    for (const BenchmarkRun &r : bench.runs())
    {
        const bool crash = r.policy == "throwing" && r.episode == 1;
        EXPECT_EQ(r.status, crash ? RunStatus::Crashed : RunStatus::Completed)
            << r.policy << " episode " << r.episode << ": " << r.error;
        if (crash)
        {
            EXPECT_NE(r.error.find("injected"), std::string::npos);
        }
    }
    // The log rewritten after every run holds all six; the crashed row has NULL metrics.
    const std::string db = dir + "/crash.db";
    ASSERT_EQ(test::convertLogs({o.logPath}, db), 0);
    EXPECT_EQ(test::query(db,
                          "SELECT p.name, r.episode, r.status, r.solved, r.tasks_completed IS NULL, "
                          "r.total_utility IS NULL, r.seed FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                          "WHERE r.solved = 0"),
              (std::vector<std::string>{"throwing,1,7,0,1,1,21"}));
    EXPECT_EQ(test::query(db, "SELECT COUNT(*) FROM runs WHERE solved = 1 AND tasks_completed IS NOT NULL"),
              (std::vector<std::string>{"5"}));
    // The other runs are those of benchmarks without the failing policy: greedy's, and the throwing policy's
    // own episodes 0 and 2 (it is greedy there).
    PolicyBenchmark alone(smallScenario(), {registered("greedy")}, options(3, seed));
    alone.run();
    for (int e = 0; e < 3; ++e)
    {
        EXPECT_EQ(alone.runs()[e].metrics.totalUtility, bench.runs()[2 * e].metrics.totalUtility);
        EXPECT_EQ(alone.runs()[e].metrics.distance, bench.runs()[2 * e].metrics.distance);
        if (e != 1)
        {
            EXPECT_EQ(alone.runs()[e].metrics.distance, bench.runs()[2 * e + 1].metrics.distance);
        }
    }
}

TEST(PolicyBenchmark, TimeoutIsRecordedAndTheNextRunGoesOn)
{
    const std::string dir = test::tempDir("bench-timeout");
    const std::uint64_t seed = 30;
    // Episode 0's first plan sleeps 3 s against a 2 s limit; episode 1 is an ordinary short greedy run.
    PolicyBenchmarkOptions o = options(2, seed);
    o.episodeTimeLimit = 2.0;
    PolicyBenchmark bench(smallScenario(),
                          {{"slow", [seed](const World &w) { return std::make_unique<SlowCoordinator>(w, seed); }, {}}},
                          o);
    bench.run();
    ASSERT_EQ(bench.runs().size(), 2u);
    EXPECT_EQ(bench.runs()[0].status, RunStatus::TimedOut);
    EXPECT_GE(bench.runs()[0].wallTime, 2.0);
    EXPECT_EQ(bench.runs()[1].status, RunStatus::Completed) << bench.runs()[1].error;
    EXPECT_GT(bench.runs()[1].metrics.steps, 0);
    bench.saveLog(dir + "/timeout.log");
    ASSERT_EQ(test::convertLogs({dir + "/timeout.log"}, dir + "/timeout.db"), 0);
    EXPECT_EQ(
        test::query(dir + "/timeout.db", "SELECT episode, status, solved, distance IS NULL FROM runs ORDER BY episode"),
        (std::vector<std::string>{"0,4,0,1", "1,6,1,0"}));
}

TEST(PolicyBenchmark, SameSeedSameLogApartFromWallClock)
{
    const std::string dir = test::tempDir("bench-determinism");
    auto runLog = [&](std::uint64_t seed, const std::string &name)
    {
        PolicyBenchmark b(smallScenario(),
                          {registered("greedy"), registered("scoba-cbs"), registered("scoba-ratio-cbs")},
                          options(2, seed));
        b.run();
        b.saveLog(dir + "/" + name);
        return test::parseLog(dir + "/" + name);
    };
    const auto a = runLog(3, "a.log"), b = runLog(3, "b.log"), c = runLog(4, "c.log");
    auto reproducible = [](const test::ParsedLog &log)
    {
        std::vector<std::string> lines{log.firstLine, log.experiment};
        for (const auto &p : log.experimentProperties)
            lines.push_back(p.first + "=" + p.second);
        for (const auto &p : log.planners)
        {
            for (const auto &l : p.commonLines)
                lines.push_back(p.name + " " + l);
            for (std::size_t r = 0; r < p.runs.size(); ++r)
                for (std::size_t k = 0; k < p.keys.size(); ++k)
                    if (p.keys[k] != "time REAL" && p.keys[k] != "memory REAL" && !isWallClock(p.keys[k]))
                        lines.push_back(p.name + " " + std::to_string(r) + " " + p.keys[k] + "=" + p.runs[r][k]);
        }
        return lines;
    };
    EXPECT_EQ(reproducible(a), reproducible(b));
    EXPECT_NE(reproducible(a), reproducible(c));
    EXPECT_NE(a.planners[0].value(0, "distance REAL"), c.planners[0].value(0, "distance REAL"));
}

TEST(PolicyBenchmark, LogsReadBackIntoTheSameRuns)
{
    const std::string dir = test::tempDir("bench-readback");
    const std::vector<BenchmarkPolicy> policies = {
        registered("greedy"),
        {"throwing", [](const World &w) { return std::make_unique<ThrowingCoordinator>(w, 41); }, {}}};
    std::vector<BenchmarkRun> written;
    std::vector<std::string> logs;
    for (int i = 0; i < 2; ++i)
    {
        PolicyBenchmark shard(smallScenario(), policies, options(3, 40, {i, 2}));
        shard.run();
        written.insert(written.end(), shard.runs().begin(), shard.runs().end());
        logs.push_back(dir + "/s" + std::to_string(i) + ".log");
        shard.saveLog(logs.back());
    }
    const BenchmarkLogContents read = readBenchmarkLogs(logs);
    EXPECT_EQ(read.experiment, "default-warehouse");
    EXPECT_EQ(read.policies, (std::vector<std::string>{"greedy", "throwing"}));
    ASSERT_EQ(read.runs.size(), written.size());
    for (const BenchmarkRun &w : written)
    {
        const auto r =
            std::find_if(read.runs.begin(), read.runs.end(),
                         [&](const BenchmarkRun &x) { return x.policy == w.policy && x.episode == w.episode; });
        ASSERT_NE(r, read.runs.end());
        EXPECT_EQ(r->seed, w.seed);
        EXPECT_EQ(r->status, w.status);
        EXPECT_EQ(r->wallTime, w.wallTime);  // shortest round-trip text: bit for bit
        if (w.status != RunStatus::Completed)
            continue;
        EXPECT_EQ(r->metrics.tasksCompleted, w.metrics.tasksCompleted);
        EXPECT_EQ(r->metrics.totalUtility, w.metrics.totalUtility);
        EXPECT_EQ(r->metrics.distance, w.metrics.distance);
        EXPECT_EQ(r->metrics.utilityPerDistance, w.metrics.utilityPerDistance);
        EXPECT_EQ(r->metrics.finishStep, w.metrics.finishStep);
        EXPECT_EQ(r->metrics.collisionSteps, w.metrics.collisionSteps);
        EXPECT_EQ(r->metrics.positionRmse, w.metrics.positionRmse);
    }
    EXPECT_EQ(std::count_if(read.runs.begin(), read.runs.end(),
                            [](const BenchmarkRun &r) { return r.status == RunStatus::Crashed; }),
              1);
    EXPECT_THROW(readBenchmarkLogs({test::writeFile(dir + "/bad.log", "OMPL version 1.5.2\nExperiment x\n")}),
                 InputError);
}

TEST(PolicyBenchmark, ParseShardAcceptsOnlyIndexOverCount)
{
    const Shard s = parseShard("2/5");
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 5);
    EXPECT_TRUE(s.contains(7));
    EXPECT_FALSE(s.contains(8));
    for (const char *bad : {"5/5", "1/0", "-1/3", "1", "a/3", "1/b", "/3", "1/", "1/3/4", " 1/3"})
        EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(PolicyBenchmark, RejectsBadOptions)
{
    EXPECT_THROW(PolicyBenchmark(smallScenario(), {registered("greedy")}, options(0, 1)), InputError);
    EXPECT_THROW(PolicyBenchmark(smallScenario(), {}, options(2, 1)), InputError);
    EXPECT_THROW(PolicyBenchmark(smallScenario(), {registered("greedy"), registered("greedy")}, options(2, 1)),
                 InputError);
}

namespace
{
    /** Greedy, except that building it for one episode seed stops the whole campaign, as a kill would. */
    BenchmarkPolicy stoppingAt(std::uint64_t seed)
    {
        return {"greedy",
                [seed](const World &w)
                {
                    if (w.seed == seed)
                        throw InputError("test", "campaign stopped");
                    return makePolicy("greedy", w);
                },
                {}};
    }

    /** The runs of a log without their wall-clock fields. */
    std::vector<std::string> runsWithoutTimes(const std::string &log)
    {
        std::vector<std::string> out;
        for (const BenchmarkRun &r : readBenchmarkLogs({log}).runs)
        {
            auto p = runProperties(r);
            p.erase("time REAL");
            p.erase("memory REAL");
            for (const fleet::MetricDefinition &d : fleet::metricTable())
                if (!d.reproducible)
                    p.erase(d.logKey());
            std::string line = r.policy;
            for (const auto &kv : p)
                line += ";" + kv.first + "=" + kv.second;
            out.push_back(line);
        }
        return out;
    }
}  // namespace

TEST(PolicyBenchmark, AStoppedCampaignResumesToTheUninterruptedLog)
{
    const std::string dir = test::tempDir("bench-resume");
    const std::uint64_t seed = 40;
    PolicyBenchmarkOptions full = options(4, seed);
    full.logPath = dir + "/full.log";
    PolicyBenchmark(smallScenario(), {registered("greedy")}, full).run();

    PolicyBenchmarkOptions part = options(4, seed);
    part.logPath = dir + "/part.log";
    EXPECT_THROW(PolicyBenchmark(smallScenario(), {stoppingAt(seed + 3)}, part).run(), InputError);
    // Stopped after three runs: the checkpoint log holds two and says it is incomplete; the journal holds three.
    const BenchmarkLogContents stopped = readBenchmarkLogs({part.logPath});
    EXPECT_EQ(stopped.runs.size(), 2u);
    EXPECT_EQ(stopped.incomplete, (std::vector<std::string>{part.logPath}));
    part.resume = true;
    PolicyBenchmark resumed(smallScenario(), {registered("greedy")}, part);
    resumed.run();
    EXPECT_EQ(runsWithoutTimes(part.logPath), runsWithoutTimes(full.logPath));
    EXPECT_TRUE(readBenchmarkLogs({part.logPath}).incomplete.empty());
    EXPECT_FALSE(std::filesystem::exists(part.logPath + ".journal")) << "the journal outlived the finished campaign";

    // Another campaign's log is refused by --resume, and logs are never pooled twice or across campaigns.
    PolicyBenchmarkOptions other = options(5, seed);
    other.logPath = part.logPath;
    other.resume = true;
    test::expectInputError([&] { PolicyBenchmark(smallScenario(), {registered("greedy")}, other).run(); },
                           {"--resume", "episodes"});
    test::expectInputError([&] { readBenchmarkLogs({full.logPath, part.logPath}); }, {"already in the logs"});
    PolicyBenchmarkOptions shorter = options(4, seed + 100);
    shorter.logPath = dir + "/other.log";
    Scenario sc = smallScenario();
    sc.maxSteps = 200;
    PolicyBenchmark(sc, {registered("greedy")}, shorter).run();
    test::expectInputError([&] { readBenchmarkLogs({full.logPath, shorter.logPath}); }, {"differs", "not pooled"});
}
