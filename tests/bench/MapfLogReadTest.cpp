// `fleet mapf-bench --from-logs`: logs written by OMPL's writer (with fleet's version line, as mapf-bench writes
// them) read back into the runs written by hand, progress properties read past; parts of one suite pool, logs of
// different suites, a log given twice and logs that are not mapf-bench logs are refused with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

#include "bench/cli/Interrupt.h"
#include "bench/report/FleetBenchmark.h"
#include "bench/report/MapfSummary.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet;
    namespace ot = ompl::tools;

    ot::Benchmark::RunProperties mapfRun(const std::string &time, const std::string &agents, bool valid,
                                         const std::string &soc, const std::string &lowerBound)
    {
        return {{"time REAL", time},
                {"agents INTEGER", agents},
                {"valid plan BOOLEAN", valid ? "1" : "0"},
                {"sum_of_costs INTEGER", soc},
                {"soc_lower_bound INTEGER", lowerBound},
                {"status ENUM", valid ? "6" : "3"}};
    }

    struct LogSpec
    {
        std::string name{"empty-8-8-even-10"};
        std::string scenHash{"fnv1a64:0123456789abcdef"};
        std::string counts{"2,4"};
        double timeLimit{5.0};
        bool withScenHash{true};
    };

    /** A log as mapf-bench writes it: CBS with progress properties, PP without; runs given by hand. */
    std::string writeLog(const std::string &path, const LogSpec &spec,
                         const std::vector<ot::Benchmark::RunProperties> &cbsRuns,
                         const std::vector<ot::Benchmark::RunProperties> &ppRuns)
    {
        FleetBenchmarkLog log(spec.name);
        auto &exp = log.experiment();
        exp.name = spec.name;
        exp.maxTime = spec.timeLimit;
        exp.maxMem = 4096;
        exp.runCount = 2;
        exp.parameters["agent_counts TEXT"] = spec.counts;
        exp.parameters["map_file TEXT"] = "/somewhere/empty-8-8.map";
        exp.parameters["map_hash TEXT"] = "fnv1a64:fedcba9876543210";
        if (spec.withScenHash)
            exp.parameters["scen_hash TEXT"] = spec.scenHash;
        exp.parameters["complete BOOLEAN"] = "1";
        ot::Benchmark::PlannerExperiment cbs;
        cbs.name = "geometric_CBS";
        cbs.runs = cbsRuns;
        for (std::size_t i = 0; i < cbsRuns.size(); ++i)
            cbs.runsProgressData.push_back({{{"time REAL", "0.01"}, {"sum of costs REAL", "12"}},
                                            {{"time REAL", "0.02"}, {"sum of costs REAL", "11"}}});
        ot::Benchmark::PlannerExperiment pp;
        pp.name = "geometric_PrioritizedPlanning";
        pp.runs = ppRuns;
        exp.planners = {cbs, pp};
        std::ostringstream text;
        EXPECT_TRUE(log.saveResultsToStream(text));
        return test::writeFile(path, text.str());
    }
}  // namespace

TEST(MapfLogRead, RunsComeBackAsWritten)
{
    const std::string dir = test::tempDir("mapf-log-read");
    const std::string log =
        writeLog(dir + "/a.log", {}, {mapfRun("0.25", "2", true, "12", "10"), mapfRun("5.0", "4", false, "", "20")},
                 {mapfRun("0.5", "2", true, "11", "10")});
    const MapfLogContents c = readMapfBenchmarkLogs({log});
    EXPECT_EQ(c.experiment, "empty-8-8-even-10");
    EXPECT_EQ(c.mapFile, "/somewhere/empty-8-8.map");
    EXPECT_EQ(c.timeLimit, "5");
    EXPECT_TRUE(c.incomplete.empty());
    ASSERT_EQ(c.runs.size(), 3u);
    EXPECT_EQ(c.runs[0].planner, "CBS");
    EXPECT_EQ(c.runs[0].agents, 2);
    EXPECT_TRUE(c.runs[0].solved);
    EXPECT_DOUBLE_EQ(c.runs[0].time, 0.25);
    EXPECT_DOUBLE_EQ(c.runs[0].sumOfCosts, 12.0);
    EXPECT_DOUBLE_EQ(c.runs[0].lowerBound, 10.0);
    EXPECT_EQ(c.runs[1].agents, 4);
    EXPECT_FALSE(c.runs[1].solved);
    EXPECT_TRUE(std::isnan(c.runs[1].sumOfCosts));
    EXPECT_DOUBLE_EQ(c.runs[1].time, 5.0);
    EXPECT_EQ(c.runs[2].planner, "PrioritizedPlanning");
    EXPECT_DOUBLE_EQ(c.runs[2].sumOfCosts, 11.0);
}

TEST(MapfLogRead, PartsOfOneSuitePoolAcrossAgentCounts)
{
    const std::string dir = test::tempDir("mapf-log-pool");
    LogSpec two, four;
    two.counts = "2";
    four.counts = "4";
    const std::string a = writeLog(dir + "/a.log", two, {mapfRun("0.1", "2", true, "12", "12")}, {});
    const std::string b = writeLog(dir + "/b.log", four, {mapfRun("0.3", "4", true, "26", "25")}, {});
    const auto rows = summarizeMapfRuns(readMapfBenchmarkLogs({a, b}).runs);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].agents, 2);
    EXPECT_EQ(rows[1].agents, 4);
    EXPECT_DOUBLE_EQ(rows[1].meanSocRatio, 26.0 / 25.0);
}

TEST(MapfLogRead, DifferentSuitesAndRepeatsAreRefused)
{
    const std::string dir = test::tempDir("mapf-log-refuse");
    const std::vector<ot::Benchmark::RunProperties> one{mapfRun("0.1", "2", true, "12", "12")};
    const std::string a = writeLog(dir + "/a.log", {}, one, {});
    LogSpec otherScen;
    otherScen.scenHash = "fnv1a64:1111111111111111";
    const std::string b = writeLog(dir + "/b.log", otherScen, one, {});
    test::expectInputError([&] { readMapfBenchmarkLogs({a, b}); }, {"b.log:", "scen_hash", "not pooled"});
    LogSpec otherName;
    otherName.name = "empty-8-8-random-1";
    const std::string c = writeLog(dir + "/c.log", otherName, one, {});
    test::expectInputError([&] { readMapfBenchmarkLogs({a, c}); }, {"c.log:2", "empty-8-8-random-1", "not pooled"});
    LogSpec otherLimit;
    otherLimit.timeLimit = 30;
    const std::string d = writeLog(dir + "/d.log", otherLimit, one, {});
    test::expectInputError([&] { readMapfBenchmarkLogs({a, d}); }, {"d.log:", "time limit 30 s", "not pooled"});
    test::expectInputError([&] { readMapfBenchmarkLogs({a, a}); }, {"a.log:1", "given twice"});
    LogSpec policyLike;
    policyLike.withScenHash = false;
    const std::string e = writeLog(dir + "/e.log", policyLike, one, {});
    test::expectInputError([&] { readMapfBenchmarkLogs({e}); }, {"e.log:", "not a fleet mapf-bench log"});
}

TEST(MapfLogRead, BadValuesAndBrokenLogsNameTheLine)
{
    const std::string dir = test::tempDir("mapf-log-bad");
    const std::string bad = writeLog(dir + "/bad.log", {}, {mapfRun("fast", "2", true, "12", "12")}, {});
    const std::string message = test::inputError([&] { readMapfBenchmarkLogs({bad}); });
    EXPECT_NE(message.find("bad.log:"), std::string::npos) << message;
    EXPECT_NE(message.find("bad value in a run line"), std::string::npos) << message;
    // The line named is the run's: it holds the bad value.
    const auto colon = message.find("bad.log:") + 8;
    const int line = std::stoi(message.substr(colon));
    std::ifstream in(bad);
    std::string text;
    for (int i = 0; i < line; ++i)
        std::getline(in, text);
    EXPECT_NE(text.find("fast; "), std::string::npos) << text;
    // A log cut before its end.
    std::ifstream whole(bad);
    std::stringstream all;
    all << whole.rdbuf();
    const std::string cut = test::writeFile(dir + "/cut.log", all.str().substr(0, all.str().size() / 2));
    test::expectInputError([&] { readMapfBenchmarkLogs({cut}); }, {"cut.log:"});
    test::expectInputError([&] { readMapfBenchmarkLogs({dir + "/missing.log"}); }, {"missing.log"});
}

// The first SIGINT or SIGTERM is recorded, not fatal; the second of the same kind ends the process as the signal
// does. In a child process (a death test), with the signal raised by the process itself: no timing involved.
TEST(InterruptGuard, FirstSignalIsRecordedSecondEndsTheProcess)
{
    for (const int sig : {SIGINT, SIGTERM})
        EXPECT_EXIT(
            {
                cli::InterruptGuard guard;
                std::raise(sig);
                if (guard.signal() != sig)
                    std::_Exit(3);
                std::raise(sig);
                std::_Exit(4);
            },
            ::testing::KilledBySignal(sig), "");
}

TEST(InterruptGuard, RestoresThePreviousHandlers)
{
    EXPECT_EXIT(
        {
            {
                cli::InterruptGuard guard;
                if (guard.signal() != 0)
                    std::_Exit(3);
            }
            std::raise(SIGINT);  // the default action again
            std::_Exit(4);
        },
        ::testing::KilledBySignal(SIGINT), "");
}
