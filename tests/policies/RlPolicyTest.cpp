// The Q-learning baseline: the update against hand computations, the state encoding against hand-computed
// buckets and indices, the table file (round trip, bad files), the rl policy (determinism, epsilon 0 never
// explores, a hand-checked reward), training determinism and the shipped table's provenance.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "allocation/policies/Policy.h"
#include "allocation/policies/RlPolicy.h"
#include "allocation/policies/RlTraining.h"
#include "core/Episode.h"
#include "core/Error.h"
#include "tests/support/TestData.h"

namespace q = fleet::qlearning;

namespace
{
    /** K = 2, one zone: 49 slot codes, |S| = 49^2 = 2401, |A| = 3. */
    q::DispatchEncoding smallEncoding()
    {
        q::DispatchEncoding e;
        e.topK = 2;
        e.zonesX = 1;
        e.zonesY = 1;
        return e;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    /** The message of the InputError \e f throws ("" when it throws nothing). */
    template <class F>
    std::string inputError(F f)
    {
        try
        {
            f();
        }
        catch (const fleet::InputError &e)
        {
            return e.what();
        }
        return "";
    }

    /** A free 9 x 3 room, robots and tasks given, travel times at 0.8 cells/s. */
    fleet::World room(const std::vector<fleet::Pose> &starts, const std::vector<fleet::Task> &tasks)
    {
        fleet::World w;
        w.seed = 5;
        w.grid = fleet::OccupancyGrid(9, 3);
        w.planning = w.grid;
        w.scenario.limits.nominalSpeed = 0.8;  // the hand computations below assume 0.8 cells/s
        w.travel = std::make_unique<fleet::TravelTimes>(w.planning, w.scenario.limits.nominalSpeed);
        w.starts = starts;
        w.tasks = tasks;
        w.scenario.robotCount = static_cast<int>(starts.size());
        w.scenario.maxSteps = 600;
        return w;
    }

    /** A table of seeded random values (so the greedy action is not the all-zero tie-break). */
    std::shared_ptr<q::QTable> randomTable(std::uint64_t seed)
    {
        auto t = std::make_shared<q::QTable>(q::DispatchEncoding{});
        std::mt19937_64 rng(seed);
        for (std::int64_t s = 0; s < t->encoding().stateCount(); ++s)
            for (int a = 0; a < t->actionCount(); ++a)
                t->setValue(s, a, static_cast<double>(rng() % 1000) / 10.0);
        return t;
    }
}  // namespace

TEST(QLearner, UpdateMatchesHandComputation)
{
    const q::DispatchEncoding e = smallEncoding();
    q::QTable t(e);
    // s has both slots filled, s' only slot 0 (slot 1 empty, so Q(s', 1) must not count in the max).
    const std::int64_t s = q::stateIndex(e, 0, {5, 7});
    const std::int64_t next = q::stateIndex(e, 0, {9, 0});
    EXPECT_EQ(s, 5 + 7 * 49);
    EXPECT_EQ(next, 9);
    t.setValue(s, 1, 1.0);
    t.setValue(next, 0, 3.0);
    t.setValue(next, 1, 10.0);  // invalid action in s'
    t.setValue(next, 2, 2.0);   // wait
    q::LearningParams p;
    p.alpha = 0.5;
    p.gamma = 0.9;
    const q::QLearner learner(p);
    // r = 4, 2 s elapsed: target 4 + 0.9^2 * max(3, 2) = 6.43; Q = 1 + 0.5 (6.43 - 1) = 3.715.
    const double error = learner.update(t, {s, 1, 4.0, next, 2.0, false});
    EXPECT_NEAR(error, 5.43, 1e-12);
    EXPECT_NEAR(t.value(s, 1), 3.715, 1e-12);
    EXPECT_EQ(t.visits(s), 1u);
    EXPECT_EQ(t.value(s, 0), 0.0);  // other actions untouched
    // Terminal: no bootstrap. Q = 3.715 + 0.5 (4 - 3.715) = 3.8575.
    learner.update(t, {s, 1, 4.0, next, 2.0, true});
    EXPECT_NEAR(t.value(s, 1), 3.8575, 1e-12);
    EXPECT_EQ(t.visits(s), 2u);
    // When the only valid actions are worth less than an invalid one, the max ignores the invalid one:
    // s' values become 3 (slot 0), 10 (invalid), 2 (wait) -> 3; with slot 0 at -1 the max is wait's 2.
    t.setValue(next, 0, -1.0);
    EXPECT_EQ(t.maxValue(next), 2.0);
    EXPECT_EQ(t.greedyAction(next), 2);
}

TEST(QLearner, EpsilonDecaysLinearlyThenStays)
{
    q::LearningParams p;  // 1.0 -> 0.05 over 60 % of the episodes
    const q::QLearner learner(p);
    EXPECT_EQ(learner.epsilon(0, 10), 1.0);
    EXPECT_NEAR(learner.epsilon(3, 10), 0.525, 1e-12);  // half way through the 6 decay episodes
    EXPECT_EQ(learner.epsilon(6, 10), 0.05);
    EXPECT_EQ(learner.epsilon(9, 10), 0.05);
}

TEST(QTable, GreedyActionBreaksTiesTowardsTheNearestTask)
{
    const q::DispatchEncoding e = smallEncoding();
    q::QTable t(e);
    const std::int64_t both = q::stateIndex(e, 0, {3, 4}), none = q::stateIndex(e, 0, {0, 0});
    EXPECT_EQ(t.greedyAction(both), 0);  // all zero: slot 0 (nearest)
    EXPECT_EQ(t.greedyAction(none), 2);  // nothing to take: wait
    t.setValue(both, 1, 0.5);
    EXPECT_EQ(t.greedyAction(both), 1);
    t.setValue(both, 2, 0.5);  // wait ties with slot 1: the task wins
    EXPECT_EQ(t.greedyAction(both), 1);
    t.setValue(both, 2, 0.6);
    EXPECT_EQ(t.greedyAction(both), 2);
}

TEST(DispatchState, BucketsAtTheirBoundaries)
{
    const q::DispatchEncoding e;  // the defaults: K = 2, zones 4 x 2, travel 5/15/40, slack 0/5/20, utility 30/50
    EXPECT_EQ(q::bucketAbove(0.0, e.travelThresholds), 0);
    EXPECT_EQ(q::bucketAbove(5.0, e.travelThresholds), 0);
    EXPECT_EQ(q::bucketAbove(5.01, e.travelThresholds), 1);
    EXPECT_EQ(q::bucketAbove(40.0, e.travelThresholds), 2);
    EXPECT_EQ(q::bucketAbove(41.0, e.travelThresholds), 3);
    EXPECT_EQ(q::slackBucket(-0.01, e.slackThresholds), 0);
    EXPECT_EQ(q::slackBucket(0.0, e.slackThresholds), 1);
    EXPECT_EQ(q::slackBucket(5.0, e.slackThresholds), 1);
    EXPECT_EQ(q::slackBucket(6.0, e.slackThresholds), 2);
    EXPECT_EQ(q::slackBucket(21.0, e.slackThresholds), 3);
    EXPECT_EQ(q::bucketAbove(30.0, e.utilityThresholds), 0);
    EXPECT_EQ(q::bucketAbove(50.0, e.utilityThresholds), 1);
    EXPECT_EQ(q::bucketAbove(50.5, e.utilityThresholds), 2);
    EXPECT_EQ(e.slotCodes(), 1 + 4 * 4 * 3);
    EXPECT_EQ(e.stateCount(), 8 * 49 * 49);
    EXPECT_LE(e.stateCount() * e.actionCount(), 1000000);
    q::DispatchEncoding big = e;
    big.topK = 4;
    EXPECT_NE(inputError([&] { big.validate("enc"); }).find("exceeds 1000000"), std::string::npos);
    big = e;
    big.slackThresholds = {0, 5, 5};
    EXPECT_NE(inputError([&] { big.validate("enc"); }).find("ascending"), std::string::npos);
}

TEST(DispatchState, ObserveRanksOpenTasksAndEncodesThemByHand)
{
    // Robot at (0, 1); tasks at columns 8, 2, 4 (row 1) and 2 (row 0): moves 8, 2, 4, 3.
    const fleet::World w = room({{0.5, 1.5, 0}}, {{0, {8, 1}, 0, 100, 2, 60, 1},
                                                  {1, {2, 1}, 0, 10, 2, 20, 1},
                                                  {2, {4, 1}, 50, 60, 3, 40, 1},
                                                  {3, {2, 0}, 0, 5, 2, 10, 1}});
    q::DispatchEncoding e;
    e.topK = 3;
    e.zonesX = 2;
    e.zonesY = 1;
    std::vector<bool> available = {true, true, true, true};
    const q::DispatchState s = q::observe(e, w, {0, 1}, 1.0, available);
    ASSERT_EQ(s.slots.size(), 3u);
    EXPECT_EQ(s.slots[0].task, 1);  // 2 moves
    EXPECT_EQ(s.slots[1].task, 3);  // 3 moves
    EXPECT_EQ(s.slots[2].task, 2);  // 4 moves; task 0 (8 moves) is fourth and left out
    // Travel = moves / 0.8 cells/s. Slack = d - max(now + travel, r) - Delta.
    EXPECT_DOUBLE_EQ(s.slots[0].travel, 2.5);
    EXPECT_DOUBLE_EQ(s.slots[0].slack, 10 - 3.5 - 2);   // 4.5: bucket 1
    EXPECT_DOUBLE_EQ(s.slots[1].slack, 5 - 4.75 - 2);   // -1.75: bucket 0 (infeasible)
    EXPECT_DOUBLE_EQ(s.slots[2].slack, 60 - 50.0 - 3);  // waits for its release: 7, bucket 2
    // Codes 1 + (travel * 4 + slack) * 3 + utility: (0,1,0) -> 4, (0,0,0) -> 1, and task 2 (travel 5 s is
    // still bucket 0, utility 40 bucket 1) (0,2,1) -> 1 + 2 * 3 + 1 = 8.
    EXPECT_EQ(s.codes, (std::vector<int>{4, 1, 8}));
    EXPECT_EQ(s.zone, 0);
    EXPECT_EQ(s.index, 4 + 1 * 49 + 8 * 49 * 49);
    EXPECT_EQ(q::decodeSlots(e, s.index), s.codes);
    EXPECT_EQ(q::zoneOf(e, w.planning, {8, 1}), 1);
    // A claimed task is not offered; fewer candidates leave empty slots (and invalid actions).
    available = {false, true, false, false};
    const q::DispatchState one = q::observe(e, w, {0, 1}, 1.0, available);
    EXPECT_EQ(one.codes, (std::vector<int>{4, 0, 0}));
    EXPECT_TRUE(q::actionValid(e, one.index, 0));
    EXPECT_FALSE(q::actionValid(e, one.index, 1));
    EXPECT_FALSE(q::actionValid(e, one.index, 2));
    EXPECT_TRUE(q::actionValid(e, one.index, 3));
}

TEST(QTable, SaveLoadRoundTripIsExact)
{
    const q::DispatchEncoding e = smallEncoding();
    q::QTable t(e);
    t.setValue(3, 0, 1.0 / 3.0);
    t.setValue(3, 2, -1e-300);
    t.setValue(2400, 1, 123456.789012345678);
    t.addVisit(3);
    t.addVisit(77);  // visited, all values zero
    t.training()["episodes"] = "12";
    t.training()["epsilon"] = "1 to 0.05 over 0.6 of the episodes";
    const std::string dir = fleet::test::tempDir("rl_roundtrip");
    t.save(dir + "/a.txt");
    const q::QTable back = q::QTable::load(dir + "/a.txt");
    EXPECT_TRUE(back == t);
    EXPECT_EQ(back.value(2400, 1), 123456.789012345678);
    EXPECT_EQ(back.visits(77), 1u);
    EXPECT_EQ(back.visitedStates(), 2);
    back.save(dir + "/b.txt");
    EXPECT_EQ(readAll(dir + "/a.txt"), readAll(dir + "/b.txt"));
}

TEST(QTable, BadFilesAreInputErrorsNamingFileAndLine)
{
    const std::string dir = fleet::test::tempDir("rl_bad");
    const std::string head =
        "# comment\nfleet-qtable 1\nencoding top_k 2 zones 1 1 travel 5 15 40 slack 0 5 20 "
        "utility 30 50\n";
    struct Case
    {
        std::string text, where, what;
    };
    const std::vector<Case> cases = {
        {"", ":0", "file ends before"},
        {"fleet-table 1\n", ":1", "not a fleet Q-table"},
        {"fleet-qtable 2\n", ":1", "unsupported Q-table version"},
        {"fleet-qtable 1\nencoding top_k 2 zones 1 1 travel 5 2 slack 0 utility\n", ":2", "ascending"},
        {"fleet-qtable 1\nencoding top_k 4 zones 1 1 travel 5 15 40 slack 0 5 20 utility 30 50\n", ":2", "exceeds"},
        {"fleet-qtable 1\nencoding top_k 2 travel 5 slack 0\n", ":2", "needs 'top_k K' and 'zones X Y'"},
        {head + "entries 1\n5 1 0.5 x 0\nend\n", ":5", "'x' is not a finite number"},
        {head + "entries 1\n5 1 0.5 0\nend\n", ":5", "3 values, got 4 words"},
        {head + "entries 1\n2401 1 0 0 0\nend\n", ":5", "outside 0..2400"},
        {head + "entries 2\n5 1 0 0 0\n5 1 0 0 0\nend\n", ":6", "ascending"},
        {head + "entries 2\n5 1 0 0 0\n", ":5", "file ends before entry 2"},
        {head + "entries 1\n5 1 0 0 nan\nend\n", ":5", "finite"},
        {head + "entries 1\n5 1 0 0 0\n", ":5", "closing 'end'"},
        {head + "entries 1\n5 1 0 0 0\nend\nmore\n", ":7", "after 'end'"},
        {head + "training episodes\nentries 0\nend\n", ":4", "training KEY VALUE"},
        {head + "entries -1\nend\n", ":4", "outside 0..2401"},
    };
    for (std::size_t k = 0; k < cases.size(); ++k)
    {
        const std::string path = fleet::test::writeFile(dir + "/bad" + std::to_string(k) + ".txt", cases[k].text);
        const std::string msg = inputError([&] { q::QTable::load(path); });
        EXPECT_NE(msg.find(path + cases[k].where + ": "), std::string::npos) << k << ": " << msg;
        EXPECT_NE(msg.find(cases[k].what), std::string::npos) << k << ": " << msg;
    }
    EXPECT_NE(inputError([&] { q::QTable::load(dir + "/missing.txt"); }).find("cannot open"), std::string::npos);
}

TEST(RlPolicy, RewardOfAServedTaskMatchesHandComputation)
{
    // One robot, one task 3 moves away, certain success: the decision at the start takes slot 0 (all-zero
    // table), the episode ends when the task succeeds, and endEpisode() closes the transition as terminal:
    // Q(s0, 0) = 0 + 0.1 (10 - 0.1 * 3 moves - 0) = 0.97.
    const fleet::World w = room({{0.5, 1.5, 0}}, {{0, {3, 1}, 0, 100, 1, 10, 1}});
    auto table = std::make_shared<q::QTable>();
    fleet::RlSettings rs;
    rs.learn = true;
    fleet::RlPolicy policy(table, rs);
    const fleet::EpisodeResult r = fleet::runEpisode(w, policy);
    policy.endEpisode(r);
    ASSERT_EQ(r.metrics.tasksCompleted, 1);
    ASSERT_EQ(policy.decisions().size(), 1u);
    // s0: zone 0, slot 0 = travel 3.75 s (bucket 0), slack 100 - 3.75 - 1 (bucket 3), utility 10 (bucket 0):
    // code 1 + (0 * 4 + 3) * 3 + 0 = 10.
    EXPECT_EQ(policy.decisions()[0].state, 10);
    EXPECT_EQ(policy.decisions()[0].task, 0);
    EXPECT_EQ(policy.updates(), 1);
    EXPECT_NEAR(table->value(10, 0), 0.97, 1e-12);
    EXPECT_EQ(table->visits(10), 1u);
}

TEST(RlPolicy, WaitingBootstrapsAndInfeasibleChoicesArePenalised)
{
    // Robot 0 sits next to task 0; task 1 at the far end has a window nobody can meet (slack < 0). The only
    // event after the start is task 1 expiring at t = 5.1 (the first step with t + 1 > 6), when the robot
    // decides again in a state s1 with task 0 alone, whose values are all zero.
    const fleet::World w = room({{0.5, 1.5, 0}}, {{0, {1, 1}, 0, 100, 1, 20, 1}, {1, {8, 1}, 0, 6, 1, 30, 1}});
    const q::DispatchEncoding e;
    std::vector<bool> all = {true, true};
    const q::DispatchState s0 = q::observe(e, w, {0, 1}, 0.0, all);
    ASSERT_EQ(s0.slots.size(), 2u);
    ASSERT_EQ(s0.slots[1].task, 1);
    EXPECT_LT(s0.slots[1].slack, 0.0);  // 8 moves = 10 s, deadline 6
    fleet::RlSettings rs;
    rs.learn = true;

    // Wait is best at the start: target 0 + 0.99^5.1 * 0, so Q(s0, wait) = 1 + 0.1 (0 - 1) = 0.9.
    auto table = std::make_shared<q::QTable>(e);
    table->setValue(s0.index, e.waitAction(), 1.0);
    fleet::RlPolicy waiter(table, rs);
    fleet::EpisodeResult r = fleet::runEpisode(w, waiter);
    waiter.endEpisode(r);
    ASSERT_GE(waiter.decisions().size(), 2u);
    EXPECT_EQ(waiter.decisions()[0].action, e.waitAction());
    EXPECT_EQ(waiter.decisions()[0].task, -1);
    EXPECT_EQ(waiter.decisions()[1].step, 51);
    EXPECT_EQ(waiter.decisions()[1].task, 0);
    EXPECT_NEAR(table->value(s0.index, e.waitAction()), 0.9, 1e-12);
    EXPECT_EQ(r.metrics.tasksCompleted, 1);

    // Slot 1 (the infeasible task) is best at the start: reward -(0.1 * 8 moves + 5), no utility, and the
    // next state is worth 0: Q(s0, 1) = 1 + 0.1 (-5.8 - 1) = 0.32.
    table = std::make_shared<q::QTable>(e);
    table->setValue(s0.index, 1, 1.0);
    fleet::RlPolicy chooser(table, rs);
    r = fleet::runEpisode(w, chooser);
    chooser.endEpisode(r);
    ASSERT_GE(chooser.decisions().size(), 2u);
    EXPECT_EQ(chooser.decisions()[0].task, 1);
    EXPECT_EQ(r.taskStatus[1], fleet::TaskStatus::Expired);
    EXPECT_NEAR(table->value(s0.index, 1), 0.32, 1e-12);
}

TEST(RlPolicy, EpisodeIsDeterministicForItsSeed)
{
    auto run = [](std::uint64_t seed)
    {
        const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), seed);
        auto policy = fleet::makePolicy("rl", w);  // the shipped table
        return fleet::runEpisode(w, *policy).metrics;
    };
    const auto a = run(3), b = run(3), c = run(4);
    EXPECT_EQ(a.distance, b.distance);  // bit for bit
    EXPECT_EQ(a.totalUtility, b.totalUtility);
    EXPECT_EQ(a.tasksCompleted, b.tasksCompleted);
    EXPECT_EQ(a.collisionSteps, b.collisionSteps);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_NE(a.distance, c.distance);
    EXPECT_GT(a.tasksCompleted, 0);
}

TEST(RlPolicy, EpsilonZeroNeverExplores)
{
    auto table = randomTable(11);
    const auto &e = table->encoding();
    // Independent greedy choice: the largest value among the filled slots and wait, ties to the lowest index.
    auto argmax = [&](const fleet::RlDecision &d)
    {
        int best = -1;
        double bestValue = 0;
        for (int a = 0; a < e.actionCount(); ++a)
        {
            if (a < e.waitAction() && a >= d.filledSlots)
                continue;
            if (best < 0 || table->value(d.state, a) > bestValue)
            {
                best = a;
                bestValue = table->value(d.state, a);
            }
        }
        return best;
    };
    int decisions = 0, differing = 0;
    for (std::uint64_t seed : {1, 2})
    {
        const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), seed);
        fleet::RlPolicy greedy(table);  // default settings: epsilon 0, no learning
        fleet::runEpisode(w, greedy);
        for (const auto &d : greedy.decisions())
        {
            EXPECT_FALSE(d.explored);
            EXPECT_EQ(d.action, argmax(d));
            ++decisions;
        }
        fleet::RlSettings explore;
        explore.epsilon = 1.0;
        fleet::RlPolicy random(table, explore);
        fleet::runEpisode(w, random);
        for (const auto &d : random.decisions())
        {
            EXPECT_TRUE(d.explored);
            differing += d.action != argmax(d) ? 1 : 0;
        }
    }
    EXPECT_GT(decisions, 4);
    EXPECT_GT(differing, 0);  // the check above would notice exploration
}

TEST(RlTraining, SameSettingsGiveTheSameTable)
{
    q::TrainingSettings ts;
    ts.episodes = 30;
    q::TrainingReport ra, rb, rc;
    const q::QTable a = q::train(fleet::defaultScenario(), ts, ra);
    const q::QTable b = q::train(fleet::defaultScenario(), ts, rb);
    EXPECT_TRUE(a == b);
    EXPECT_EQ(ra.decisions, ra.updates);  // every decision's transition is closed once
    EXPECT_GT(ra.explored, 0);
    EXPECT_GT(a.visitedStates(), 1);
    EXPECT_EQ(a.training().at("episodes"), "30");
    EXPECT_EQ(a.training().at("first_seed"), "1000000");
    ts.firstSeed = 2000000;
    const q::QTable c = q::train(fleet::defaultScenario(), ts, rc);
    EXPECT_FALSE(a == c);
}

TEST(RlPolicy, ShippedTableIsWhatTrainingWithTheDefaultsWrites)
{
    // `fleet train-rl` with its defaults trains with these settings on the default scenario (the CLI test
    // rl_train_defaults_reproduce_table checks the command itself); retrain and compare the whole file.
    const std::string path = fleet::defaultRlTablePath();
    EXPECT_EQ(path, fleet::test::sourcePath("data/rl/q_table_default.txt"));
    const q::TrainingSettings defaults;
    q::TrainingReport report;
    std::ostringstream retrained;
    q::train(fleet::defaultScenario(), defaults, report).write(retrained);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream shipped;
    shipped << in.rdbuf();
    ASSERT_FALSE(shipped.str().empty()) << path;
    EXPECT_TRUE(retrained.str() == shipped.str())
        << "the shipped table is not what the defaults train today; when the simulator changes what training "
           "sees, retrain it: fleet train-rl --output data/rl/q_table_default.txt";
    const q::QTable t = q::QTable::load(path);
    EXPECT_TRUE(t.encoding() == defaults.encoding);
    EXPECT_EQ(t.training().at("episodes"), std::to_string(defaults.episodes));
    EXPECT_EQ(t.training().at("first_seed"), std::to_string(defaults.firstSeed));
    EXPECT_EQ(t.training().at("alpha"), "0.1");
    EXPECT_EQ(t.training().at("gamma_per_second"), "0.99");
    EXPECT_EQ(t.training().at("scenario"), fleet::defaultScenario().name);
    EXPECT_GT(t.visitedStates(), 100);
}

TEST(RlPolicy, ScenarioNamesItsTable)
{
    const std::string dir = fleet::test::tempDir("rl_scenario");
    q::QTable t(q::DispatchEncoding{});
    t.setValue(0, 3, 2.5);
    t.save(dir + "/mine.txt");
    auto worldWith = [&](const std::string &policySection)
    {
        const std::string path =
            fleet::test::writeFile(dir + "/s.yaml", fleet::defaultScenarioText() + "\npolicy:\n" + policySection);
        return fleet::buildWorld(fleet::loadScenario(path), 1);
    };
    const fleet::World w = worldWith("  rl_table: mine.txt\n");  // relative to the scenario's folder
    auto policy = fleet::makePolicy("rl", w);
    const auto *rl = dynamic_cast<const fleet::RlPolicy *>(policy.get());
    ASSERT_NE(rl, nullptr);
    EXPECT_EQ(rl->table().value(0, 3), 2.5);
    const fleet::World missing = worldWith("  rl_table: missing.txt\n");
    EXPECT_NE(inputError([&] { fleet::makePolicy("rl", missing); }).find(dir + "/missing.txt"), std::string::npos);
    const fleet::World bad = worldWith("  rl_table: [1, 2]\n");
    EXPECT_NE(inputError([&] { fleet::makePolicy("rl", bad); }).find("policy.rl_table"), std::string::npos);
}
