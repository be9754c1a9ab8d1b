// Scenario YAML: the default scenario, the generator, and every bad-input class with file, line and field.
#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/World.h"
#include "core/io/MapIO.h"
#include "tests/support/TestData.h"

using fleet::test::expectInputError;

namespace
{
    fleet::Scenario parse(const std::string &text)
    {
        return fleet::parseScenario(text, "s.yaml", fleet::test::sourcePath("data"));
    }

    const char *kTaskList = R"(
map:
  file: movingai/maps/warehouse-20-40-10-2-2.map
robots:
  starts: [[1.5, 1.5, 0.0]]
tasks:
  list:
    - {id: 4, location: [5, 1], release: 0, deadline: 50, duration: 2, utility: 10, success: 0.9}
)";
}  // namespace

TEST(Scenario, DefaultScenarioBuildsTheDocumentedWorld)
{
    const fleet::Scenario sc = fleet::defaultScenario();
    EXPECT_EQ(sc.taskGenerator.count, 6);
    EXPECT_EQ(sc.maxSteps, 1000);
    EXPECT_EQ(sc.robotCount, 4);
    const fleet::World w = fleet::buildWorld(sc, 1);
    EXPECT_EQ(w.grid.width(), 36);
    EXPECT_EQ(w.grid.height(), 22);
    ASSERT_EQ(w.robotCount(), 4);
    ASSERT_EQ(w.tasks.size(), 6u);
    for (const auto &s : w.starts)
    {
        EXPECT_TRUE(w.spawnZone->contains(fleet::cellOf({s.x, s.y})));
        EXPECT_TRUE(w.planning.free(fleet::cellOf({s.x, s.y})));
    }
    for (const auto &t : w.tasks)
    {
        EXPECT_TRUE(w.planning.free(t.cell));
        EXPECT_FALSE(w.spawnZone->contains(t.cell));
        EXPECT_LE(t.release + t.duration, t.deadline);
        // Some robot can arrive, serve and finish inside the window (at nominal speed from its start).
        bool someone = false;
        for (const auto &s : w.starts)
        {
            const auto tau = w.travel->seconds(fleet::cellOf({s.x, s.y}), t.cell);
            someone |= tau && std::max(t.release, *tau) + t.duration <= t.deadline;
        }
        EXPECT_TRUE(someone) << "task " << t.id;
    }
}

TEST(Scenario, SameSeedSameWorldDifferentSeedDifferentTasks)
{
    const auto sc = fleet::defaultScenario();
    const auto a = fleet::buildWorld(sc, 5), b = fleet::buildWorld(sc, 5), c = fleet::buildWorld(sc, 6);
    ASSERT_TRUE(a.grid == c.grid);  // the layout is fixed by map.generator.seed
    bool differ = false;
    for (std::size_t j = 0; j < a.tasks.size(); ++j)
    {
        EXPECT_EQ(a.tasks[j].cell, b.tasks[j].cell);
        EXPECT_EQ(a.tasks[j].deadline, b.tasks[j].deadline);
        differ |= a.tasks[j].cell != c.tasks[j].cell;
    }
    EXPECT_TRUE(differ);
}

TEST(Scenario, GeneratedWarehouseHasWallsShelvesAndOneConnectedFreeSpace)
{
    fleet::WarehouseParams p;
    const auto w = fleet::generateWarehouse(p);
    for (int x = 0; x < p.width; ++x)
        EXPECT_TRUE(w.grid.blocked(x, 0) && w.grid.blocked(x, p.height - 1));
    std::vector<int> labels;
    EXPECT_EQ(fleet::labelComponents(w.grid, labels), 1);
    const int shelves = w.grid.cellCount() - w.grid.freeCount() - 2 * (p.width + p.height - 2);
    EXPECT_GT(shelves, 50);
    for (int y = w.spawnZone.y; y < w.spawnZone.y + w.spawnZone.height; ++y)
        for (int x = w.spawnZone.x; x < w.spawnZone.x + w.spawnZone.width; ++x)
            EXPECT_TRUE(w.grid.free(x, y));
}

TEST(Scenario, ListedTasksAndStartsAreRead)
{
    const auto sc = parse(kTaskList);
    ASSERT_EQ(sc.tasks.size(), 1u);
    EXPECT_EQ(sc.tasks[0].id, 4);
    EXPECT_DOUBLE_EQ(sc.tasks[0].success, 0.9);
    EXPECT_EQ(sc.robotCount, 1);
    const auto w = fleet::buildWorld(sc, 1);
    EXPECT_EQ(w.tasks[0].cell, (fleet::Cell{5, 1}));
}

TEST(Scenario, RejectsBadFieldsNamingFileLineAndField)
{
    expectInputError([] { parse("limits:\n  radius: -1\n"); }, {"s.yaml:2", "limits.radius", "[0.001, 100]", "got -1"});
    expectInputError([] { parse("limits:\n  v_max: fast\n"); }, {"s.yaml:2", "limits.v_max", "number"});
    expectInputError([] { parse("robots:\n  count: 0\n"); }, {"s.yaml:2", "robots.count"});
    expectInputError([] { parse("dt: 0\n"); }, {"s.yaml:1", "dt"});
    expectInputError([] { parse("limtis:\n  v_max: 1\n"); }, {"s.yaml:1", "limtis", "unknown field"});
    expectInputError(
        []
        {
            parse(
                "tasks:\n  list:\n    - {id: 1, location: [1, 1], release: 9, deadline: 3, duration: 1, "
                "utility: 1}\n");
        },
        {"s.yaml:3", "tasks.list[0].deadline", "before the release"});
    expectInputError(
        [] { parse("tasks:\n  list:\n    - {id: 1, location: [1, 1], release: 0, deadline: 3, utility: 1}\n"); },
        {"tasks.list[0].duration", "missing"});
    expectInputError([] { parse("tasks:\n  release: [5, 1]\n"); }, {"s.yaml:2", "tasks.release"});
    expectInputError([] { fleet::buildWorld(parse("map:\n  file: nothere.map\n"), 1); },
                     {"nothere.map", "cannot open"});
    expectInputError([] { fleet::loadScenario("/nonexistent/scenario.yaml"); }, {"/nonexistent/scenario.yaml"});
    expectInputError([] { parse("seed: [1\n"); }, {"s.yaml", "YAML"});
}

TEST(Scenario, RejectsStartsAndTasksInObstaclesOrUnreachable)
{
    const auto map = fleet::readMap(fleet::test::sourcePath("data/movingai/maps/warehouse-20-40-10-2-2.map"));
    // Find a blocked cell and a free one far from everything for the cases below.
    fleet::Cell blocked{-1, -1};
    for (int i = 0; i < map.cellCount() && blocked.x < 0; ++i)
        if (map.blocked(map.cellAt(i)))
            blocked = map.cellAt(i);
    ASSERT_GE(blocked.x, 0);
    std::string startInWall = kTaskList;
    const std::string cell = "[" + std::to_string(blocked.x + 0.5) + ", " + std::to_string(blocked.y + 0.5) + ", 0]";
    startInWall.replace(startInWall.find("[1.5, 1.5, 0.0]"), 15, cell);
    expectInputError([&] { fleet::buildWorld(parse(startInWall), 1); }, {"robots.starts[0]", "obstacle"});
    std::string taskInWall = kTaskList;
    taskInWall.replace(taskInWall.find("[5, 1]"), 6,
                       "[" + std::to_string(blocked.x) + ", " + std::to_string(blocked.y) + "]");
    expectInputError([&] { fleet::buildWorld(parse(taskInWall), 1); }, {"tasks.list[0].location", "obstacle"});
    // An enclosed free pocket: a 5 x 5 ASCII map with a walled-in centre cell.
    const std::string dir = fleet::test::tempDir("scenario");
    fleet::test::writeFile(dir + "/pocket.grid", "fleet-grid 5 5\n.....\n.###.\n.#.#.\n.###.\n.....\n");
    const std::string pocket =
        "map: {file: pocket.grid}\nrobots: {starts: [[0.5, 0.5, 0]]}\n"
        "limits: {radius: 0.3, delta_min: 0.5}\n"
        "tasks:\n  list:\n    - {id: 0, location: [2, 2], release: 0, deadline: 50, duration: 1, "
        "utility: 1}\n";
    expectInputError([&] { fleet::buildWorld(fleet::parseScenario(pocket, "p.yaml", dir), 1); },
                     {"p.yaml", "tasks.list[0].location", "cannot be reached"});
    const std::string robotInPocket =
        "map: {file: pocket.grid}\nrobots: {starts: [[0.5, 0.5, 0], [2.5, 2.5, 0]]}\n"
        "limits: {radius: 0.3, delta_min: 0.5}\n"
        "tasks:\n  list:\n    - {id: 0, location: [4, 4], release: 0, deadline: 50, "
        "duration: 1, utility: 1}\n";
    expectInputError([&] { fleet::buildWorld(fleet::parseScenario(robotInPocket, "q.yaml", dir), 1); },
                     {"q.yaml", "robots.starts[1]", "no task can be reached"});
}

namespace
{
    std::string errorOf(const std::string &text)
    {
        try
        {
            parse(text);
        }
        catch (const fleet::InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(Scenario, ErrorsAreLocatedAsFileLineFieldProblem)
{
    EXPECT_EQ(errorOf("limits:\n  radius: -1\n"), "s.yaml:2: limits.radius: must be in [0.001, 100], got -1");
    EXPECT_EQ(errorOf("robots:\n  starts:\n    - [1.5, 1.5, 0]\n    - [2.5, 1.5, 0]\n    - [3.5, fast, 0]\n"),
              "s.yaml:5: robots.starts[2][1]: expected a number, got 'fast'");
    EXPECT_EQ(errorOf("tasks:\n  reveal: later\n"),
              "s.yaml:2: tasks.reveal: expected one of at_start, at_release, got 'later'");
    EXPECT_EQ(errorOf("limits: {footprint: hexagon}\n"),
              "s.yaml:1: limits.footprint: expected one of disc, box, got 'hexagon'");
    EXPECT_EQ(errorOf("tasks:\n  list:\n    - {id: 1, location: [1.5, 1], release: 0, deadline: 9, duration: 1, "
                      "utility: 1}\n"),
              "s.yaml:3: tasks.list[0].location[0]: expected an integer, got '1.5'");
    EXPECT_EQ(errorOf("limits: {box: [0.8, 0]}\n"), "s.yaml:1: limits.box[1]: must be in [0.001, 100], got 0");
    EXPECT_EQ(errorOf("limits: {v_max: 0.5}\n"), "s.yaml:1: limits.nominal_speed: must not exceed limits.v_max");
    EXPECT_EQ(errorOf("tasks:\n  success: [0.5, 1.5]\n"),
              "s.yaml:2: tasks.success: must be [min, max] with 0 <= min <= max <= 1");
}

TEST(Scenario, WrongYamlTypesAreInputErrors)
{
    // A list, mapping or scalar where another YAML type is expected is an InputError naming file, line and field.
    EXPECT_EQ(errorOf("limits:\n  v_max: [1]\n"), "s.yaml:2: limits.v_max: expected a number, got a list");
    EXPECT_EQ(errorOf("limits: 5\n"), "s.yaml:1: limits: expected a mapping, got '5'");
    EXPECT_EQ(errorOf("name: {first: a}\n"), "s.yaml:1: name: expected a string, got a mapping");
    EXPECT_EQ(errorOf("limits: {footprint: [disc]}\n"),
              "s.yaml:1: limits.footprint: expected one of disc, box, got a list");
    EXPECT_EQ(errorOf("robots: {count: 2.5}\n"), "s.yaml:1: robots.count: expected an integer, got '2.5'");
    EXPECT_EQ(errorOf("robots: {starts: [[1, 2]]}\n"),
              "s.yaml:1: robots.starts[0]: expected a list of 3 numbers, got 2");
    EXPECT_EQ(errorOf("robots: {starts: {x: 1}}\n"),
              "s.yaml:1: robots.starts: expected a non-empty list, got a mapping");
    EXPECT_EQ(errorOf("controller: {heading_scaling: maybe}\n"),
              "s.yaml:1: controller.heading_scaling: expected true or false, got 'maybe'");
    EXPECT_EQ(errorOf("tasks: {list: {id: 1}}\n"), "s.yaml:1: tasks.list: expected a list, got a mapping");
    EXPECT_EQ(errorOf("tasks: {list: [5]}\n"), "s.yaml:1: tasks.list[0]: expected a mapping, got '5'");
    EXPECT_EQ(errorOf("tasks: {release: 5}\n"), "s.yaml:1: tasks.release: expected a list of 2 numbers, got '5'");
    EXPECT_EQ(errorOf("map: {generator: {width: [40]}}\n"),
              "s.yaml:1: map.generator.width: expected an integer, got a list");
    EXPECT_EQ(errorOf("- a\n- b\n"), "s.yaml:1: expected a mapping, got a list");
    EXPECT_EQ(errorOf("seed: 2\ndt:\n"), "s.yaml:2: dt: expected a value, got nothing");
}
