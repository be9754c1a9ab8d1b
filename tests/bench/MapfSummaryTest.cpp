// The MAPF benchmark summary: success rate, mean time over every run and SoC / lower bound over the solved runs,
// per planner and agent count, checked against values worked out by hand; the table shows them, the plot is
// written in the format of its extension.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "bench/report/MapfSummary.h"
#include "core/Error.h"
#include "tests/support/TestData.h"

namespace
{
    using namespace fleet;

    MapfRunRecord run(const std::string &planner, int agents, bool solved, double time, double soc, double lb)
    {
        MapfRunRecord r;
        r.planner = planner;
        r.agents = agents;
        r.solved = solved;
        r.time = time;
        r.sumOfCosts = solved ? soc : std::nan("");
        r.lowerBound = lb;
        return r;
    }

    std::vector<MapfRunRecord> sample()
    {
        return {run("ECBS", 8, true, 0.5, 30, 25), run("CBS", 8, false, 2.0, 0, 25), run("CBS", 4, true, 0.1, 12, 12),
                run("CBS", 8, true, 1.0, 26, 25),  run("CBS", 4, true, 0.3, 13, 12), run("ECBS", 4, true, 0.2, 12, 12),
                run("ECBS", 8, false, 2.0, 0, 25)};
    }
}  // namespace

TEST(MapfSummary, RatesTimesAndCostRatiosMatchHandComputation)
{
    const auto rows = summarizeMapfRuns(sample());
    ASSERT_EQ(rows.size(), 4u);
    // Planners in order of first appearance, agent counts ascending.
    EXPECT_EQ(rows[0].planner, "ECBS");
    EXPECT_EQ(rows[0].agents, 4);
    EXPECT_EQ(rows[1].planner, "ECBS");
    EXPECT_EQ(rows[1].agents, 8);
    EXPECT_EQ(rows[2].planner, "CBS");
    EXPECT_EQ(rows[2].agents, 4);
    EXPECT_EQ(rows[3].agents, 8);
    // ECBS, 8 agents: 1 of 2 solved; time (0.5 + 2.0) / 2; ratio 30/25.
    EXPECT_EQ(rows[1].runs, 2);
    EXPECT_EQ(rows[1].solved, 1);
    EXPECT_DOUBLE_EQ(rows[1].successRate, 0.5);
    EXPECT_DOUBLE_EQ(rows[1].meanTime, 1.25);
    EXPECT_DOUBLE_EQ(rows[1].meanSocRatio, 1.2);
    // CBS, 4 agents: 2 of 2; time 0.2; ratio (12/12 + 13/12) / 2 = 25/24.
    EXPECT_DOUBLE_EQ(rows[2].successRate, 1.0);
    EXPECT_DOUBLE_EQ(rows[2].meanTime, 0.2);
    EXPECT_DOUBLE_EQ(rows[2].meanSocRatio, 25.0 / 24.0);
    // CBS, 8 agents: (26/25) from the one solved run; the failed run's time counts.
    EXPECT_DOUBLE_EQ(rows[3].meanSocRatio, 26.0 / 25.0);
    EXPECT_DOUBLE_EQ(rows[3].meanTime, 1.5);
    // No solved run: no ratio.
    const auto none = summarizeMapfRuns({run("LaCAM", 3, false, 1.0, 0, 9)});
    ASSERT_EQ(none.size(), 1u);
    EXPECT_TRUE(std::isnan(none[0].meanSocRatio));
    EXPECT_DOUBLE_EQ(none[0].successRate, 0.0);
}

TEST(MapfSummary, TableAndPlotShowTheRows)
{
    const auto rows = summarizeMapfRuns(sample());
    const std::string table = mapfSummaryTable("### suite", rows);
    EXPECT_NE(table.find("| ECBS | 8 | 2 | 0.50 (1/2) | 1.250 | 1.200 |"), std::string::npos) << table;
    EXPECT_NE(table.find("| CBS | 4 | 2 | 1.00 (2/2) | 0.200 | 1.042 |"), std::string::npos) << table;
    const auto none = summarizeMapfRuns({run("LaCAM", 3, false, 1.0, 0, 9)});
    EXPECT_NE(mapfSummaryTable("t", none).find("| LaCAM | 3 | 1 | 0.00 (0/1) | 1.000 | - |"), std::string::npos);

    const std::string dir = test::tempDir("mapf-summary");
    auto head = [](const std::string &path, std::size_t n)
    {
        std::ifstream in(path, std::ios::binary);
        std::string s(n, '\0');
        in.read(&s[0], static_cast<std::streamsize>(n));
        return s;
    };
    drawMapfSummaryPlot(dir + "/s.png", "suite", rows);
    EXPECT_EQ(head(dir + "/s.png", 8), std::string("\x89PNG\r\n\x1a\n", 8));
    drawMapfSummaryPlot(dir + "/s.svg", "suite", rows);
    EXPECT_NE(head(dir + "/s.svg", 200).find("<svg"), std::string::npos);
    drawMapfSummaryPlot(dir + "/s.pdf", "suite", none);
    EXPECT_EQ(head(dir + "/s.pdf", 5), "%PDF-");
    test::expectInputError([&] { drawMapfSummaryPlot(dir + "/s.jpg", "suite", rows); }, {"s.jpg", ".png"});
}
