// Table I statistics against hand computations and closed forms: Student t CDF for 1 and 2 degrees of freedom
// (Cauchy and the closed form), tabulated 97.5% quantiles, mean / sample sd / interval of given numbers, the
// Markdown layout, and the box-plot five numbers.
#include <gtest/gtest.h>

#include <cairo.h>
#include <cmath>
#include <fstream>

#include "bench/report/BoxPlot.h"
#include "bench/report/Table.h"
#include "tests/support/TestData.h"

using namespace fleet;

TEST(Table, StudentTCdfMatchesClosedForms)
{
    for (double t : {-30.0, -3.0, -1.0, -0.2, 0.0, 0.5, 1.0, 2.5, 12.0, 300.0})
    {
        EXPECT_NEAR(studentTCdf(t, 1.0), 0.5 + std::atan(t) / M_PI, 1e-12) << t;  // Cauchy
        EXPECT_NEAR(studentTCdf(t, 2.0), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-12) << t;
    }
    // Large dof: the standard normal
    EXPECT_NEAR(studentTCdf(1.959963984540054, 1e7), 0.975, 1e-6);
}

TEST(Table, StudentTQuantilesMatchTheTables)
{
    // t_{0.975, dof} from standard tables (4 decimals) and the closed forms for 1 and 2 dof
    EXPECT_NEAR(studentTQuantile(0.975, 1), std::tan(M_PI * (0.975 - 0.5)), 1e-9);
    EXPECT_NEAR(studentTQuantile(0.975, 2), 4.302652729749463, 1e-9);  // (2p-1) sqrt(2 / (1 - (2p-1)^2))
    EXPECT_NEAR(studentTQuantile(0.975, 4), 2.7764, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.975, 7), 2.3646, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.975, 9), 2.2622, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.975, 29), 2.0452, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.975, 99), 1.9842, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.025, 9), -2.2622, 5e-5);
    EXPECT_NEAR(studentTQuantile(0.5, 3), 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(studentTQuantile(1.0, 3)));
}

TEST(Table, SummaryOfGivenNumbersMatchesHandComputation)
{
    // 2 4 4 4 5 5 7 9: mean 5, squared deviations sum to 32, s = sqrt(32 / 7); t_{0.975,7} = 2.364624251592785
    const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
    EXPECT_EQ(s.n, 8);
    EXPECT_DOUBLE_EQ(s.mean, 5.0);
    EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
    const double half = 2.364624251592785 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);
    EXPECT_NEAR(s.lo, 5.0 - half, 1e-9);
    EXPECT_NEAR(s.hi, 5.0 + half, 1e-9);
    EXPECT_EQ(formatCell(s, 2), "5.00 ± 2.14 [3.21, 6.79]");

    const Summary one = summarize({3.5});
    EXPECT_EQ(one.n, 1);
    EXPECT_EQ(one.mean, 3.5);
    EXPECT_TRUE(std::isnan(one.sd));
    EXPECT_EQ(formatCell(one, 1), "3.5 ± n/a");
    EXPECT_EQ(formatCell(summarize({}), 1), "-");
    // Values that round to zero print without a sign; others keep theirs.
    EXPECT_EQ(formatCell(fleet::Summary{10, -0.004, 0.02, -0.3, -0.03}, 1), "0.0 ± 0.0 [-0.3, 0.0]");
    EXPECT_EQ(formatCell(fleet::Summary{10, -0.05, 0.02, -0.3, -0.06}, 1), "-0.1 ± 0.0 [-0.3, -0.1]");
    const Summary constant = summarize({4, 4, 4});
    EXPECT_EQ(constant.sd, 0.0);
    EXPECT_EQ(constant.lo, 4.0);
}

TEST(Table, MarkdownHasOneRowPerMetricAndOneColumnPerPolicy)
{
    BenchmarkRun a, b, c, crashed;
    a.policy = b.policy = "p1";
    c.policy = crashed.policy = "p2";
    a.metrics.tasksCompleted = 2;
    b.metrics.tasksCompleted = 4;
    c.metrics.tasksCompleted = 5;
    a.metrics.totalUtility = 10;
    b.metrics.totalUtility = 30;
    c.metrics.totalUtility = 7;
    a.metrics.finishStep = 120;
    b.metrics.finishStep = -1;  // not all tasks resolved: left out of the finish-step row
    c.metrics.finishStep = 80;
    a.servedExpectedUtility = 10;
    b.servedExpectedUtility = 30;
    a.offlineOptimum = 20;  // fraction 10 / 20
    b.offlineOptimum = 40;  // fraction 30 / 40; c has no optimum: left out of both optimum rows
    crashed.status = RunStatus::Crashed;
    crashed.metrics.tasksCompleted = 99;  // must not count
    crashed.offlineOptimum = 5;
    const std::vector<std::string> policies = {"p1", "p2"};
    const auto rows = tableRows(policies, {a, b, c, crashed}, false);
    ASSERT_EQ(rows.size(), 16u);
    EXPECT_EQ(rows[0].label, "Tasks Completed");
    EXPECT_EQ(rows[0].perPolicy[0], (std::vector<double>{2, 4}));
    EXPECT_EQ(rows[0].perPolicy[1], (std::vector<double>{5}));
    EXPECT_EQ(rows[7].label, "Finish step");
    EXPECT_EQ(rows[7].perPolicy[0], (std::vector<double>{120}));
    EXPECT_EQ(rows[9].label, "Obstacle contacts (reverted steps)");
    EXPECT_EQ(rows[10].label, "Planner fallbacks (events)");
    EXPECT_EQ(rows[11].label, "Throughput (tasks/min)");
    EXPECT_EQ(rows[13].label, "Open tasks at end");
    EXPECT_EQ(rows[14].label, "Offline optimum");
    EXPECT_EQ(rows[14].perPolicy[0], (std::vector<double>{20, 40}));
    EXPECT_TRUE(rows[14].perPolicy[1].empty());
    EXPECT_EQ(rows[15].label, "Fraction of optimum");
    EXPECT_EQ(rows[15].perPolicy[0], (std::vector<double>{0.5, 0.75}));
    EXPECT_TRUE(rows[15].perPolicy[1].empty());
    EXPECT_EQ(tableRows(policies, {a}, true).size(), 21u);  // + planning time, per event (3), real-time factor

    const std::string md = benchmarkTable("T", policies, {a, b, c, crashed}, false);
    // A count, tasks {2, 4}: mean 3, s = sqrt(2); the bootstrap means are 2, 3, 4 (probabilities 1/4, 1/2, 1/4),
    // so the interval is [2, 4]. A real, utility {10, 30}: half = t(0.975, 1) * sqrt(200) / sqrt(2) = 127.062.
    EXPECT_NE(md.find("| Metric | p1 | p2 |\n| --- | --- | --- |\n"), std::string::npos) << md;
    EXPECT_NE(md.find("| Tasks Completed | 3.00 ± 1.41 [2.00, 4.00] | 5.00 ± n/a (n=1) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| Total Utility | 20.0 ± 14.1 [-107.1, 147.1] | 7.0 ± n/a (n=1) |"), std::string::npos) << md;
    EXPECT_NE(md.find("| Finish step | 120.0 ± n/a (n=1) |"), std::string::npos) << md;
    EXPECT_NE(md.find("p2: 1 crashed and 0 timed out of 2 runs"), std::string::npos) << md;
}

TEST(BoxPlot, FiveNumbersAndOutliers)
{
    // 1..9 and 100: ranks p (n-1) = 2.25, 4.5, 6.75 -> 3.25, 5.5, 7.75; IQR 4.5, fences -3.5 and 14.5
    const BoxStats b = boxStats({9, 1, 100, 2, 3, 4, 5, 6, 7, 8});
    EXPECT_EQ(b.n, 10);
    EXPECT_DOUBLE_EQ(b.q1, 3.25);
    EXPECT_DOUBLE_EQ(b.median, 5.5);
    EXPECT_DOUBLE_EQ(b.q3, 7.75);
    EXPECT_EQ(b.whiskerLow, 1.0);
    EXPECT_EQ(b.whiskerHigh, 9.0);
    EXPECT_EQ(b.outliers, (std::vector<double>{100.0}));
    EXPECT_DOUBLE_EQ(b.mean, 14.5);
    const BoxStats single = boxStats({4});
    EXPECT_EQ(single.median, 4.0);
    EXPECT_EQ(single.whiskerLow, 4.0);
    EXPECT_EQ(boxStats({}).n, 0);
}

TEST(BoxPlot, WritesOnePngPerMetric)
{
    const std::string dir = test::tempDir("boxplots") + "/plots";
    MetricSamples row{"Total Utility", "total_utility", "utility", 1, false, {{10, 20, 30, 25}, {5, 6}, {}}};
    MetricSamples flat{"Collisions (events)", "collision_events", "events", 2, true, {{0, 0}, {0, 0}, {0}}};
    const auto paths = writeBoxPlots(dir, {"a", "b", "c"}, {row, flat}, "test");
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(paths[0], dir + "/total_utility.png");
    for (const std::string &p : paths)
    {
        cairo_surface_t *s = cairo_image_surface_create_from_png(p.c_str());
        ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << p;
        EXPECT_EQ(cairo_image_surface_get_width(s), 760);
        EXPECT_EQ(cairo_image_surface_get_height(s), 480);
        // Something besides the white background was drawn inside the plot area.
        const unsigned char *data = cairo_image_surface_get_data(s);
        const int stride = cairo_image_surface_get_stride(s);
        int coloured = 0;
        for (int y = 60; y < 410; ++y)
            for (int x = 90; x < 730; ++x)
            {
                const unsigned char *px = data + y * stride + 4 * x;
                coloured += (px[0] != px[1] || px[1] != px[2]) ? 1 : 0;
            }
        EXPECT_GT(coloured, 100) << p;
        cairo_surface_destroy(s);
    }
}

TEST(Table, PairedDifferencesMatchEpisodesByIndex)
{
    // Episodes 0, 1, 2: greedy 10, 20, 30; p 12, 20, 37 -> differences 2, 0, 7 (mean 3, s = sqrt(13),
    // half-width t(0.975, 2) * s / sqrt(3) = 4.302653 * 3.605551 / 1.732051 = 8.957). A crashed p run and a p
    // episode greedy lacks do not count.
    std::vector<BenchmarkRun> runs;
    auto add = [&runs](const std::string &policy, int episode, double utility, RunStatus status)
    {
        BenchmarkRun r;
        r.policy = policy;
        r.episode = episode;
        r.metrics.totalUtility = utility;
        r.status = status;
        runs.push_back(r);
    };
    for (int e = 0; e < 3; ++e)
        add("greedy", e, 10.0 * (e + 1), RunStatus::Completed);
    add("p", 2, 37, RunStatus::Completed);  // out of order on purpose
    add("p", 0, 12, RunStatus::Completed);
    add("p", 1, 20, RunStatus::Completed);
    add("p", 3, 99, RunStatus::Completed);
    add("q", 0, 1, RunStatus::Crashed);
    const std::string text = pairedUtilityDifferences({"greedy", "p", "q"}, runs, "greedy");
    EXPECT_NE(text.find("- p: 3.0 ± 3.6 [-6.0, 12.0] (n=3, higher in 2, equal in 1)"), std::string::npos) << text;
    EXPECT_EQ(text.find("- q:"), std::string::npos) << text;
    EXPECT_EQ(pairedUtilityDifferences({"p", "q"}, runs, "greedy"), "");
}

TEST(Table, CountIntervalsNeverLeaveTheObservedRange)
{
    // One contact in 100 episodes: the t interval goes below 0, the bootstrap interval of a count does not.
    std::vector<double> rare(100, 0.0);
    rare[17] = 1.0;
    EXPECT_LT(summarize(rare).lo, 0.0);
    const Summary r = summarizeCount(rare);
    EXPECT_DOUBLE_EQ(r.mean, 0.01);
    EXPECT_DOUBLE_EQ(r.sd, summarize(rare).sd);
    EXPECT_EQ(r.lo, 0.0);
    EXPECT_GT(r.hi, 0.0);
    EXPECT_EQ(summarizeCount(rare).hi, r.hi);  // a fixed seed: the same interval every time
    // Exact bootstrap distributions worked out by hand. {0, 1}: resample means 0, 1/2, 1 with probabilities
    // 1/4, 1/2, 1/4, so the 2.5th and 97.5th percentiles are 0 and 1.
    const Summary two = summarizeCount({0, 1});
    EXPECT_EQ(two.lo, 0.0);
    EXPECT_EQ(two.hi, 1.0);
    // {0, 0, 0, 4}: the mean is k with k ~ Binomial(4, 1/4); P(k <= 2) = 0.949 < 0.975 <= P(k <= 3) = 0.996.
    const Summary four = summarizeCount({0, 0, 0, 4});
    EXPECT_EQ(four.lo, 0.0);
    EXPECT_EQ(four.hi, 3.0);
    const Summary constant = summarizeCount({2, 2, 2});
    EXPECT_EQ(constant.lo, 2.0);
    EXPECT_EQ(constant.hi, 2.0);
    EXPECT_TRUE(std::isnan(summarizeCount({3}).lo));
}

TEST(Table, OptimumHeadroomCountsTheEpisodesBelowEveryTaskServed)
{
    // Episode 0: optimum 10 of 20 (below); episode 1: 30 of 30 (every task served); a second policy's run of
    // episode 0 counts once; episode 2 has no optimum (more tasks than the exact solver takes).
    BenchmarkRun a, b, c, d;
    a.episode = c.episode = 0;
    b.episode = 1;
    d.episode = 2;
    a.offlineOptimum = c.offlineOptimum = 10;
    a.everyTaskExpectedUtility = c.everyTaskExpectedUtility = 20;
    b.offlineOptimum = b.everyTaskExpectedUtility = 30;
    d.everyTaskExpectedUtility = 40;
    a.policy = b.policy = d.policy = "p1";
    c.policy = "p2";
    // Ratios 0.5 and 1: mean 0.75, s = sqrt(0.125) = 0.354, half-width t(0.975, 1) s / sqrt(2) = 3.177.
    EXPECT_EQ(optimumHeadroom({a, b, c, d}),
              "\nOffline optimum below \"every task served\" (sum of p_j u_j over all tasks) in 1 of 2 episodes; "
              "optimum / every task served: 0.750 ± 0.354 [-2.427, 3.927].\n");
    EXPECT_EQ(optimumHeadroom({d}), "");
}

TEST(Table, TheFractionOfTheOptimumIsExpectedAgainstExpected)
{
    BenchmarkRun r;
    r.metrics.totalUtility = 50;  // realised: not what the fraction uses
    r.servedExpectedUtility = 30;
    r.offlineOptimum = 40;
    EXPECT_DOUBLE_EQ(r.fractionOfOptimum(), 0.75);
    const BenchmarkRun back = runFromProperties("p", runProperties(r));
    EXPECT_EQ(back.servedExpectedUtility, 30);
    EXPECT_EQ(back.offlineOptimum, 40);
    r.everyTaskExpectedUtility = 45;
    EXPECT_EQ(runFromProperties("p", runProperties(r)).everyTaskExpectedUtility, 45);
}
