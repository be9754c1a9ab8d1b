// League of Robot Runners problem files: the reader on hand-written files whose row-major cell indices are worked
// out by hand, the pool rule of revealing tasks, and every malformed input as a located error.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/Episode.h"
#include "core/World.h"
#include "core/io/LorrProblem.h"
#include "tests/support/TestData.h"

using fleet::test::expectInputError;

namespace
{
    // 5 columns x 3 rows, one obstacle at column 2 of row 1:
    //   row 0: .....   indices 0..4
    //   row 1: ..@..   indices 5..9 (7 blocked)
    //   row 2: .....   indices 10..14
    const char *kMap = "type octile\nheight 3\nwidth 5\nmap\n.....\n..@..\n.....\n";

    /** Writes a problem with these agents and tasks files into a fresh folder; returns the JSON's path. */
    std::string writeProblem(const std::string &tag, const std::string &agents, const std::string &tasks,
                             const std::string &json = "")
    {
        const std::string dir = fleet::test::tempDir("lorr-" + tag);
        fleet::test::writeFile(dir + "/tiny.map", kMap);
        fleet::test::writeFile(dir + "/tiny.agents", agents);
        fleet::test::writeFile(dir + "/tiny.tasks", tasks);
        return fleet::test::writeFile(
            dir + "/problem.json",
            json.empty() ? "{\n  \"mapFile\": \"tiny.map\",\n  \"agentFile\": \"tiny.agents\",\n  \"teamSize\": 2,\n"
                           "  \"taskFile\": \"tiny.tasks\",\n  \"numTasksReveal\": 1.5,\n"
                           "  \"taskAssignmentStrategy\": \"roundrobin\"\n}\n"
                         : json);
    }

    /** A scenario on the problem: no noise, a 60 s horizon. */
    std::string scenarioText(const std::string &problem)
    {
        return "map:\n  lorr: " + problem +
               "\nnoise: {sigma_v: 0, sigma_omega: 0}\ntasks:\n  stream:\n    horizon: 60\n  duration: [1, 2]\n"
               "  utility: [10, 20]\n";
    }

    /** Records, at every plan() call, which tasks are revealed (not hidden) and how many are unresolved; plans
        nothing. */
    class RevealRecorder : public fleet::Coordinator
    {
    public:
        std::string name() const override
        {
            return "reveal-recorder";
        }
        void reset(const fleet::World &) override
        {
        }
        std::vector<std::optional<fleet::RobotPlan>> plan(const fleet::Snapshot &s) override
        {
            std::vector<bool> revealed;
            int unresolved = 0;
            for (fleet::TaskStatus t : s.tasks)
            {
                revealed.push_back(t != fleet::TaskStatus::Hidden);
                unresolved += t != fleet::TaskStatus::Hidden && !fleet::resolved(t);
            }
            seen.push_back(revealed);
            unresolvedCounts.push_back(unresolved);
            return std::vector<std::optional<fleet::RobotPlan>>(s.robots.size());
        }
        std::vector<std::vector<bool>> seen;
        std::vector<int> unresolvedCounts;
    };
}  // namespace

TEST(LorrProblem, AgentsAndTasksFilesAreReadAsRowMajorIndices)
{
    std::istringstream agents("3\n0\n9\n14\n");
    EXPECT_EQ(fleet::parseLorrAgents(agents, "a"), (std::vector<int>{0, 9, 14}));
    std::istringstream tasks("3\n4\n11,3\n 6 , 8 \n");  // a one-errand task, then two of two errands
    EXPECT_EQ(fleet::parseLorrTasks(tasks, "t"), (std::vector<std::vector<int>>{{4}, {11, 3}, {6, 8}}));
    // Index 9 on a 5-wide map: row 9 / 5 = 1, column 9 - 5 = 4.
    EXPECT_EQ(fleet::lorrCell(9, 5), (fleet::Cell{4, 1}));
    EXPECT_EQ(fleet::lorrCell(11, 5), (fleet::Cell{1, 2}));
}

TEST(LorrProblem, ScenarioTakesMapStartsAndTasksFromTheProblem)
{
    const std::string problem = writeProblem("world", "3\n0\n9\n14\n", "3\n4\n11,3\n6\n");
    const fleet::Scenario sc = fleet::parseScenario(scenarioText(problem), "s.yaml", ".");
    EXPECT_EQ(sc.robotCount, 2);  // teamSize, not the three agents the file lists
    const fleet::World w = fleet::buildWorld(sc, 3);
    EXPECT_EQ(w.grid.width(), 5);
    EXPECT_EQ(w.grid.height(), 3);
    EXPECT_TRUE(w.grid.blocked(2, 1));  // the '@' of row 1
    ASSERT_EQ(w.starts.size(), 2u);
    EXPECT_DOUBLE_EQ(w.starts[0].x, 0.5);  // index 0: (0, 0)
    EXPECT_DOUBLE_EQ(w.starts[0].y, 0.5);
    EXPECT_DOUBLE_EQ(w.starts[1].x, 4.5);  // index 9: (4, 1)
    EXPECT_DOUBLE_EQ(w.starts[1].y, 1.5);
    // One task per errand in file order: 4 -> (4, 0); 11 -> (1, 2), 3 -> (3, 0); 6 -> (1, 1).
    ASSERT_EQ(w.tasks.size(), 4u);
    const std::vector<fleet::Cell> cells{{4, 0}, {1, 2}, {3, 0}, {1, 1}};
    for (std::size_t j = 0; j < cells.size(); ++j)
    {
        EXPECT_EQ(w.tasks[j].cell, cells[j]) << j;
        EXPECT_GE(w.tasks[j].utility, 10.0);
        EXPECT_LE(w.tasks[j].utility, 20.0);
        EXPECT_GT(w.tasks[j].deadline, 60.0);  // no window inside the episode
    }
    EXPECT_EQ(w.revealPool, 3);  // floor(1.5 x 2 robots)
    EXPECT_EQ(sc.maxSteps, 600);
}

TEST(LorrProblem, TasksAreRevealedInFileOrderKeepingThePoolFull)
{
    // Six one-errand tasks, pool floor(1.5 x 2) = 3; nobody serves anything, so the pool never moves.
    const std::string problem = writeProblem("pool", "2\n0\n14\n", "6\n1\n2\n3\n4\n10\n11\n");
    const fleet::World w = fleet::buildWorld(fleet::parseScenario(scenarioText(problem), "s.yaml", "."), 1);
    RevealRecorder c;
    const auto r = fleet::runEpisode(w, c);
    ASSERT_FALSE(c.seen.empty());
    EXPECT_EQ(c.seen[0], (std::vector<bool>{true, true, true, false, false, false}));
    EXPECT_EQ(r.metrics.steps, 600);  // a stream runs its whole horizon
    EXPECT_EQ(r.metrics.openTasksAtEnd, 3);
}

TEST(LorrProblem, ResolvedTasksRevealTheNextInOrder)
{
    // Pool of 1 (numTasksReveal 0.5 x 2 robots); a task that is resolved makes room for the next one.
    const std::string problem =
        writeProblem("next", "2\n0\n14\n", "3\n4\n10\n2\n",
                     "{\"mapFile\": \"tiny.map\", \"agentFile\": \"tiny.agents\", \"taskFile\": \"tiny.tasks\", "
                     "\"teamSize\": 2, \"numTasksReveal\": 0.5}");
    fleet::Scenario sc = fleet::parseScenario(scenarioText(problem), "s.yaml", ".");
    fleet::World w = fleet::buildWorld(sc, 1);
    ASSERT_EQ(w.revealPool, 1);
    // Make the first task expire at 1 s: the episode resolves it, and the second is revealed.
    w.tasks[0].deadline = w.tasks[0].duration + 1.0;
    RevealRecorder c;
    fleet::runEpisode(w, c);
    ASSERT_GE(c.seen.size(), 2u);
    EXPECT_EQ(c.seen[0], (std::vector<bool>{true, false, false}));
    EXPECT_EQ(c.seen[1], (std::vector<bool>{true, true, false}));
    for (int n : c.unresolvedCounts)
        EXPECT_LE(n, 1);
}

TEST(LorrProblem, MalformedFilesAreLocatedErrors)
{
    std::istringstream shortList("3\n0\n9\n");
    expectInputError([&] { fleet::parseLorrAgents(shortList, "a.agents"); }, {"a.agents", "announces 3", "has 2"});
    std::istringstream word("1\nseven\n");
    expectInputError([&] { fleet::parseLorrAgents(word, "a.agents"); }, {"a.agents:2", "seven"});
    std::istringstream two("1\n3 4\n");
    expectInputError([&] { fleet::parseLorrAgents(two, "a.agents"); }, {"a.agents:2", "one cell index"});
    std::istringstream negative("1\n-4\n");
    expectInputError([&] { fleet::parseLorrTasks(negative, "t.tasks"); }, {"t.tasks:2", "-4"});
    std::istringstream empty("");
    expectInputError([&] { fleet::parseLorrTasks(empty, "t.tasks"); }, {"t.tasks", "empty"});

    const std::string missing = writeProblem(
        "missing", "1\n0\n", "1\n4\n", "{\"mapFile\": \"tiny.map\", \"agentFile\": \"tiny.agents\", \"teamSize\": 1}");
    expectInputError([&] { fleet::readLorrProblem(missing); }, {"problem.json", "taskFile", "missing"});
    const std::string team = writeProblem(
        "team", "1\n0\n", "1\n4\n",
        "{\"mapFile\": \"tiny.map\", \"agentFile\": \"tiny.agents\", \"taskFile\": \"tiny.tasks\", \"teamSize\": 2}");
    expectInputError([&] { fleet::readLorrProblem(team); }, {"problem.json:1", "teamSize", "lists 1 agents"});
    const std::string outside = writeProblem("outside", "2\n0\n15\n", "1\n4\n");
    expectInputError([&] { fleet::buildWorld(fleet::parseScenario(scenarioText(outside), "s.yaml", "."), 1); },
                     {"problem.json", "agent 1", "cell index 15", "outside"});
    const std::string onWall = writeProblem("wall", "2\n0\n14\n", "1\n7\n");
    expectInputError([&] { fleet::buildWorld(fleet::parseScenario(scenarioText(onWall), "s.yaml", "."), 1); },
                     {"problem.json", "task 0", "(2, 1)", "obstacle"});
    const std::string ok = writeProblem("conflicts", "2\n0\n14\n", "1\n4\n");
    expectInputError([&] { fleet::parseScenario("map:\n  lorr: " + ok + "\n", "s.yaml", "."); },
                     {"s.yaml", "tasks.stream", "League of Robot Runners"});
    expectInputError(
        [&] { fleet::parseScenario("map:\n  lorr: " + ok + "\nrobots:\n  starts: [[0.5, 0.5, 0]]\n", "s.yaml", "."); },
        {"s.yaml:4", "robots.starts"});
    expectInputError(
        [&]
        {
            fleet::parseScenario(
                "map:\n  lorr: " + ok + "\ntasks:\n  stream:\n    horizon: 10\n    arrivals: {poisson: 1}\n", "s.yaml",
                ".");
        },
        {"s.yaml:6", "tasks.stream.arrivals", "League of Robot Runners"});
}
