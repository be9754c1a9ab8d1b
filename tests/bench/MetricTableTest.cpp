// The one table of metrics: every metric of metricTable() appears in the JSON of `fleet run`, its text table, the
// benchmark log (written and read back, bit for bit) and Table I, driven by the table itself; and a few metrics
// against hand-written expectations that do not come from the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "allocation/policies/Policy.h"
#include "bench/report/EpisodeReport.h"
#include "bench/report/PolicyBenchmark.h"
#include "bench/report/Table.h"
#include "core/MetricTable.h"
#include "core/World.h"
#include "tests/bench/BenchTestSupport.h"
#include "tests/support/TestData.h"

using namespace fleet;

namespace
{
    /** Metrics with a different value for every row of the table (reals not exactly representable in short
        decimal text, so that a lossy writer is caught). */
    EpisodeMetrics distinctMetrics()
    {
        EpisodeMetrics m;
        int k = 0;
        for (const MetricDefinition &d : metricTable())
        {
            ++k;
            d.set(m, d.type == MetricType::Integer ? 10.0 * k : k + 1.0 / 3.0);
        }
        return m;
    }

    /** Equal values, NaN equal to NaN. */
    bool same(double a, double b)
    {
        return (std::isnan(a) && std::isnan(b)) || a == b;
    }

    std::string textTable(const EpisodeMetrics &m, bool timing)
    {
        const World world = buildWorld(defaultScenario(), 1);
        EpisodeResult result;
        result.metrics = m;
        std::ostringstream out;
        printMetricsTable(out, world, "p", result, timing);
        return out.str();
    }
}  // namespace

TEST(MetricTable, KeysAreUniqueAndNamesAreLogSafe)
{
    std::set<std::string> keys, labels;
    for (const MetricDefinition &d : metricTable())
    {
        EXPECT_TRUE(keys.insert(d.key).second) << d.key;
        EXPECT_TRUE(labels.insert(d.runLabel).second) << d.runLabel;
        // The converter turns "name TYPE" into a column: letters, digits and '_' only.
        EXPECT_EQ(d.key.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_"), std::string::npos) << d.key;
        EXPECT_EQ(d.type == MetricType::Integer, d.integer != nullptr) << d.key;
        EXPECT_EQ(d.type == MetricType::Real, d.real != nullptr) << d.key;
        EXPECT_EQ(findMetric(d.key), &d);
    }
    EXPECT_EQ(findMetric("no_such_metric"), nullptr);
}

TEST(MetricTable, EveryMetricIsInTheJsonAndTheTextTable)
{
    const EpisodeMetrics m = distinctMetrics();
    for (const bool timing : {false, true})
    {
        const nlohmann::ordered_json j = metricsJson(m, timing);
        const std::string text = textTable(m, timing);
        std::size_t expected = 0;
        for (const MetricDefinition &d : metricTable())
        {
            const bool shown = d.reproducible || timing;
            expected += shown ? 1 : 0;
            ASSERT_EQ(j.contains(d.key), shown) << d.key;
            const auto line = text.find("\n  " + d.runLabel + " ");
            ASSERT_EQ(line != std::string::npos, shown) << d.key << "\n" << text;
            if (!shown)
                continue;
            EXPECT_EQ(j[d.key].get<double>(), d.value(m)) << d.key;
            // The row shows the value: the integer, or the real to the row's decimals.
            std::ostringstream value;
            if (d.type == MetricType::Integer)
                value << m.*d.integer;
            else
                value << std::fixed << std::setprecision(d.runDecimals) << m.*d.real;
            const std::string row = text.substr(line + 1, text.find('\n', line + 1) - line - 1);
            EXPECT_NE(row.find(" " + value.str()), std::string::npos) << row;
        }
        EXPECT_EQ(j.size(), expected);  // nothing but the table's metrics
    }
}

TEST(MetricTable, EveryMetricRoundTripsThroughTheLogProperties)
{
    BenchmarkRun run;
    run.policy = "p";
    run.metrics = distinctMetrics();
    const auto properties = runProperties(run);
    const BenchmarkRun back = runFromProperties("p", properties);
    for (const MetricDefinition &d : metricTable())
    {
        ASSERT_TRUE(properties.count(d.logKey())) << d.logKey();
        EXPECT_FALSE(properties.at(d.logKey()).empty()) << d.logKey();
        EXPECT_EQ(d.value(back.metrics), d.value(run.metrics)) << d.key;  // bit for bit
    }
    // A crashed run: every metric NULL, optional ones read back as absent.
    run.status = RunStatus::Crashed;
    const auto empty = runProperties(run);
    const BenchmarkRun crashed = runFromProperties("p", empty);
    EXPECT_EQ(crashed.status, RunStatus::Crashed);
    for (const MetricDefinition &d : metricTable())
    {
        EXPECT_EQ(empty.at(d.logKey()), "") << d.key;
        EXPECT_EQ(d.present(crashed.metrics), !d.optional()) << d.key;
    }
}

TEST(MetricTable, EveryMetricIsInALogWrittenAndReadBack)
{
    Scenario sc = defaultScenario();
    sc.maxSteps = 300;
    PolicyBenchmarkOptions o;
    o.episodes = 2;
    o.seed = 7;
    PolicyBenchmark bench(sc, {{"greedy", [](const World &w) { return makePolicy("greedy", w); }, {}}}, o);
    bench.run();
    const std::string log = test::tempDir("metric-table") + "/m.log";
    bench.saveLog(log);
    // The log's run properties, read with the tests' own parser.
    const test::ParsedLog parsed = test::parseLog(log);
    ASSERT_EQ(parsed.planners.size(), 1u);
    const std::set<std::string> keys(parsed.planners[0].keys.begin(), parsed.planners[0].keys.end());
    const BenchmarkLogContents read = readBenchmarkLogs({log});
    ASSERT_EQ(read.runs.size(), bench.runs().size());
    for (std::size_t r = 0; r < read.runs.size(); ++r)
    {
        ASSERT_EQ(bench.runs()[r].status, RunStatus::Completed) << bench.runs()[r].error;
        for (const MetricDefinition &d : metricTable())
        {
            EXPECT_TRUE(keys.count(d.logKey())) << d.logKey();
            EXPECT_TRUE(same(d.value(read.runs[r].metrics), d.value(bench.runs()[r].metrics))) << d.key;
            EXPECT_EQ(d.present(read.runs[r].metrics), d.present(bench.runs()[r].metrics)) << d.key;
        }
    }
}

TEST(MetricTable, EveryTableILabelIsARowOfTableI)
{
    BenchmarkRun run;
    run.policy = "p";
    run.metrics = distinctMetrics();
    for (const bool timing : {false, true})
    {
        const auto rows = tableRows({"p"}, {run}, timing);
        for (const MetricDefinition &d : metricTable())
        {
            const auto row =
                std::find_if(rows.begin(), rows.end(), [&](const MetricSamples &s) { return s.key == d.key; });
            if (d.tableLabel.empty() || (!d.reproducible && !timing))
            {
                EXPECT_EQ(row, rows.end()) << d.key;
                continue;
            }
            ASSERT_NE(row, rows.end()) << d.key;
            EXPECT_EQ(row->label, d.tableLabel);
            EXPECT_EQ(row->decimals, d.tableDecimals);
            EXPECT_EQ(row->perPolicy[0], (std::vector<double>{d.value(run.metrics)})) << d.key;
        }
    }
}

TEST(MetricTable, HandWrittenExpectations)
{
    // Written out by hand, not from the table: what a user of the JSON, the log and the tables relies on.
    EpisodeMetrics m;
    m.tasksCompleted = 3;
    m.totalUtility = 12.5;
    m.finishStep = -1;  // some task still open
    m.meanNees = std::nan("");
    m.planningTime = 0.25;
    const std::string json = metricsJson(m, false).dump();
    EXPECT_NE(json.find("\"tasks_completed\":3,\"total_utility\":12.5,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"finish_step\":-1,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"mean_nees\":null"), std::string::npos) << json;
    EXPECT_EQ(json.find("planning_time"), std::string::npos) << json;  // wall clock: only with timing
    EXPECT_NE(metricsJson(m, true).dump().find("\"planning_time\":0.25"), std::string::npos);

    BenchmarkRun run;
    run.metrics = m;
    const auto p = runProperties(run);
    EXPECT_EQ(p.at("tasks_completed INTEGER"), "3");
    EXPECT_EQ(p.at("total_utility REAL"), "12.5");
    EXPECT_EQ(p.at("finish_step INTEGER"), "");  // NULL
    EXPECT_EQ(p.at("all_resolved BOOLEAN"), "0");
    EXPECT_EQ(p.at("mean_nees REAL"), "");
    EXPECT_EQ(p.at("planning_time REAL"), "0.25");

    const std::string text = textTable(m, false);
    EXPECT_NE(text.find("\n  tasks completed (C)               3 / 6\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  total utility (U_tot)             12.50\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  finish step                       - (not all tasks resolved)\n"), std::string::npos)
        << text;
    EXPECT_NE(text.find("\n  mean NEES (3-D)                   - (estimation off)\n"), std::string::npos) << text;

    std::vector<std::string> labels;
    for (const MetricSamples &row : tableRows({"p"}, {run}, true))
        labels.push_back(row.label);
    EXPECT_EQ(labels, (std::vector<std::string>{"Tasks Completed",
                                                "Total Utility",
                                                "Total Distance",
                                                "Collisions (events)",
                                                "Collisions (steps)",
                                                "Utility/Distance",
                                                "Utility/Step",
                                                "Finish step",
                                                "Deadline misses",
                                                "Obstacle contacts (reverted steps)",
                                                "Planner fallbacks (events)",
                                                "Throughput (tasks/min)",
                                                "Utility/min",
                                                "Open tasks at end",
                                                "Offline optimum",
                                                "Fraction of optimum",
                                                "Planning time (s)",
                                                "Planning time/event, mean (s)",
                                                "Planning time/event, p95 (s)",
                                                "Planning time/event, max (s)",
                                                "Real-time factor"}));
    EXPECT_TRUE(tableRows({"p"}, {run}, true)[7].perPolicy[0].empty());  // no finish step to average
}
