// Lifelong task streams: parsing, the generated arrivals and locations checked against independent counts, and
// the episode's lifelong metrics against hand computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/Episode.h"
#include "core/MetricTable.h"
#include "core/World.h"
#include "tests/support/TestData.h"

using fleet::test::expectInputError;

namespace
{
    fleet::Scenario parse(const std::string &text)
    {
        return fleet::parseScenario(text, "s.yaml", fleet::test::sourcePath("data"));
    }

    /** The default generated warehouse with a stream section. */
    fleet::Scenario streamScenario(const std::string &stream, const std::string &extra = "")
    {
        return parse("noise: {sigma_v: 0, sigma_omega: 0}\ntasks:\n  stream:\n" + stream + extra);
    }

    /** Plans nothing: every robot stays idle. */
    class Idle : public fleet::Coordinator
    {
    public:
        std::string name() const override
        {
            return "idle";
        }
        void reset(const fleet::World &) override
        {
        }
        std::vector<std::optional<fleet::RobotPlan>> plan(const fleet::Snapshot &s) override
        {
            return std::vector<std::optional<fleet::RobotPlan>>(s.robots.size());
        }
    };
}  // namespace

TEST(Lifelong, GivenReleaseTimesAreTheTasksReleases)
{
    const fleet::Scenario sc = streamScenario("    horizon: 100\n    arrivals: {times: [0, 2.5, 2.5, 40, 99]}\n");
    EXPECT_TRUE(sc.stream.enabled);
    EXPECT_TRUE(sc.revealAtRelease);
    EXPECT_EQ(sc.maxSteps, 1000);  // 100 s of dt 0.1
    const fleet::World w = fleet::buildWorld(sc, 4);
    ASSERT_EQ(w.tasks.size(), 5u);
    const double expected[] = {0, 2.5, 2.5, 40, 99};
    for (std::size_t j = 0; j < w.tasks.size(); ++j)
    {
        EXPECT_EQ(w.tasks[j].release, expected[j]);
        EXPECT_TRUE(w.planning.free(w.tasks[j].cell));
        EXPECT_GE(w.tasks[j].deadline, w.tasks[j].release + w.tasks[j].duration + sc.taskGenerator.slackMin);
    }
}

TEST(Lifelong, PoissonArrivalsMatchTheRateAndStayInTheHorizon)
{
    // rate 2 / s over 2000 s: N ~ Poisson(4000), sd 63; the gaps are exponential with mean 0.5 s.
    const fleet::World w = fleet::buildWorld(streamScenario("    horizon: 2000\n    arrivals: {poisson: 2}\n"), 11);
    const double n = static_cast<double>(w.tasks.size());
    EXPECT_NEAR(n, 4000.0, 5 * std::sqrt(4000.0));
    double previous = 0.0;
    int shortGaps = 0;  // gaps below the median ln 2 / rate: half of them
    for (const fleet::Task &t : w.tasks)
    {
        EXPECT_GE(t.release, previous);
        EXPECT_LT(t.release, 2000.0);
        shortGaps += t.release - previous < std::log(2.0) / 2.0;
        previous = t.release;
    }
    EXPECT_NEAR(shortGaps / n, 0.5, 5 * std::sqrt(0.25 / n));
    // Same seed, same stream; another seed, another.
    const fleet::World again = fleet::buildWorld(streamScenario("    horizon: 2000\n    arrivals: {poisson: 2}\n"), 11);
    ASSERT_EQ(again.tasks.size(), w.tasks.size());
    for (std::size_t j = 0; j < w.tasks.size(); ++j)
    {
        EXPECT_EQ(again.tasks[j].release, w.tasks[j].release);
        EXPECT_EQ(again.tasks[j].cell, w.tasks[j].cell);
        EXPECT_EQ(again.tasks[j].utility, w.tasks[j].utility);
    }
    const fleet::World other = fleet::buildWorld(streamScenario("    horizon: 2000\n    arrivals: {poisson: 2}\n"), 12);
    EXPECT_NE(other.tasks[0].release, w.tasks[0].release);
}

TEST(Lifelong, LocationsComeFromTheNamedZonesOnly)
{
    // Two zones of the generated map; the stream names one rectangle of each (cells checked independently below).
    const fleet::Scenario sc = streamScenario("    horizon: 200\n    arrivals: {poisson: 1}\n    zones: [a, b]\n",
                                              "  zones:\n    a: [[1, 1, 5, 1]]\n    b: [[20, 1, 3, 2]]\n    c: "
                                              "[[1, 10, 30, 5]]\n");
    const fleet::World w = fleet::buildWorld(sc, 2);
    ASSERT_GT(w.tasks.size(), 100u);
    int inA = 0, inB = 0;
    for (const fleet::Task &t : w.tasks)
    {
        const bool a = t.cell.y == 1 && t.cell.x >= 1 && t.cell.x <= 5;
        const bool b = t.cell.y >= 1 && t.cell.y <= 2 && t.cell.x >= 20 && t.cell.x <= 22;
        EXPECT_TRUE(a || b) << t.cell.x << ", " << t.cell.y;
        inA += a;
        inB += b;
    }
    EXPECT_GT(inA, 0);
    EXPECT_GT(inB, 0);
}

TEST(Lifelong, EpisodeRunsTheHorizonAndCountsOpenTasksAndThroughput)
{
    // Nobody serves: the episode still runs all 300 steps; tasks released by then are open unless they expired.
    const fleet::Scenario sc =
        streamScenario("    horizon: 30\n    arrivals: {times: [0, 10, 29.95]}\n", "  slack: [1000, 1000]\n");
    const fleet::World w = fleet::buildWorld(sc, 1);
    Idle idle;
    const auto r = fleet::runEpisode(w, idle);
    EXPECT_EQ(r.metrics.steps, 300);
    // Step 299 is at t = 29.9 < 29.95: the last task is never released, so two are open at the end.
    EXPECT_EQ(r.metrics.openTasksAtEnd, 2);
    EXPECT_EQ(r.metrics.tasksCompleted, 0);
    EXPECT_EQ(r.metrics.throughputPerMinute, 0.0);
    // The replanning events: the start and one release (t = 10).
    ASSERT_EQ(r.replanEvents.size(), 2u);
    EXPECT_EQ(r.replanEvents[1].reason, fleet::ReplanReason::TaskReleased);
}

TEST(Lifelong, PlanningTimeStatisticsAreThoseOfTheEvents)
{
    const fleet::World w = fleet::buildWorld(
        streamScenario("    horizon: 20\n    arrivals: {times: [1, 2, 3, 4, 5, 6, 7]}\n", "  slack: [1000, 1000]\n"),
        1);
    Idle idle;
    const auto r = fleet::runEpisode(w, idle);
    const auto &m = r.metrics;
    std::vector<double> s;
    for (const auto &e : r.replanEvents)
        s.push_back(e.planningSeconds);
    ASSERT_EQ(s.size(), 8u);
    std::sort(s.begin(), s.end());
    double sum = 0;
    for (double v : s)
        sum += v;
    EXPECT_DOUBLE_EQ(m.planningTimeMean, sum / 8);
    EXPECT_EQ(m.planningTimeMax, s.back());
    EXPECT_EQ(m.planningTimeP95, s.back());  // nearest rank: ceil(0.95 x 8) = 8th of 8
    EXPECT_GT(m.realtimeFactor, 0.0);
    for (const char *key : {"planning_time_mean", "planning_time_p95", "planning_time_max", "realtime_factor"})
    {
        ASSERT_NE(fleet::findMetric(key), nullptr) << key;
        EXPECT_FALSE(fleet::findMetric(key)->reproducible) << key;
    }
    for (const char *key : {"throughput_per_minute", "utility_per_minute", "open_tasks_at_end", "collision_events",
                            "collision_steps", "obstacle_contacts"})
    {
        ASSERT_NE(fleet::findMetric(key), nullptr) << key;
        EXPECT_TRUE(fleet::findMetric(key)->reproducible) << key;
        EXPECT_FALSE(fleet::findMetric(key)->tableLabel.empty()) << key;  // a row of Table I
    }
}

TEST(Lifelong, BadStreamsAreLocatedErrors)
{
    expectInputError([] { parse("tasks:\n  stream:\n    arrivals: {poisson: 1}\n"); },
                     {"s.yaml:3", "tasks.stream.horizon", "missing"});
    expectInputError([] { parse("tasks:\n  stream:\n    horizon: 10\n"); }, {"tasks.stream.arrivals", "missing"});
    expectInputError([] { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 0}\n"); },
                     {"s.yaml:4", "tasks.stream.arrivals.poisson"});
    expectInputError([] { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1, times: [1]}\n"); },
                     {"s.yaml:4", "tasks.stream.arrivals", "one of"});
    expectInputError([] { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {times: [3, 1]}\n"); },
                     {"s.yaml:4", "increasing"});
    expectInputError([] { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {times: [11]}\n"); },
                     {"s.yaml:4", "tasks.stream.arrivals.times"});
    expectInputError([] { parse("tasks:\n  count: 3\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n"); },
                     {"s.yaml:2", "tasks.count", "stream"});
    expectInputError([] { parse("max_steps: 5\ntasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n"); },
                     {"s.yaml:1", "max_steps", "horizon"});
    expectInputError(
        [] { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n    zones: [nowhere]\n"); },
        {"s.yaml:5", "tasks.stream.zones[0]", "no zone 'nowhere'"});
    expectInputError([] { parse("tasks:\n  zones:\n    a: [[1, 1, 0, 1]]\n"); }, {"s.yaml:3", "tasks.zones.a[0]"});
    expectInputError(
        []
        { parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n  zones:\n    a: [[1, 1, 2, 2]]\n"); },
        {"tasks.zones", "no zone is named"});
    // A zone entirely inside shelves or walls has no cell to draw from.
    expectInputError(
        []
        {
            fleet::buildWorld(parse("tasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n    zones: [w]\n"
                                    "  zones:\n    w: [[0, 0, 1, 1]]\n"),
                              1);
        },
        {"s.yaml: tasks.stream.zones", "no free cell"});
}
