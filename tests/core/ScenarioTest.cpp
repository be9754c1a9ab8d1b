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
  starts: [[1, 1, 0.0]]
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
    const std::string cell = "[" + std::to_string(blocked.x) + ", " + std::to_string(blocked.y) + ", 0]";
    startInWall.replace(startInWall.find("[1, 1, 0.0]"), 11, cell);
    expectInputError([&] { fleet::buildWorld(parse(startInWall), 1); }, {"robots.starts[0]", "obstacle"});
    std::string taskInWall = kTaskList;
    taskInWall.replace(taskInWall.find("[5, 1]"), 6,
                       "[" + std::to_string(blocked.x) + ", " + std::to_string(blocked.y) + "]");
    expectInputError([&] { fleet::buildWorld(parse(taskInWall), 1); }, {"tasks.list[0].location", "obstacle"});
    // An enclosed free pocket: a 5 x 5 ASCII map with a walled-in centre cell.
    const std::string dir = fleet::test::tempDir("scenario");
    fleet::test::writeFile(dir + "/pocket.grid", "fleet-grid 5 5\n.....\n.###.\n.#.#.\n.###.\n.....\n");
    const std::string pocket =
        "map: {file: pocket.grid}\nrobots: {starts: [[0, 0, 0]]}\n"
        "limits: {radius: 0.3, delta_min: 0.5}\n"
        "tasks:\n  list:\n    - {id: 0, location: [2, 2], release: 0, deadline: 50, duration: 1, "
        "utility: 1}\n";
    expectInputError([&] { fleet::buildWorld(fleet::parseScenario(pocket, "p.yaml", dir), 1); },
                     {"p.yaml", "tasks.list[0].location", "cannot be reached"});
    const std::string robotInPocket =
        "map: {file: pocket.grid}\nrobots: {starts: [[0, 0, 0], [2, 2, 0]]}\n"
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
    EXPECT_EQ(errorOf("robots:\n  starts:\n    - [1, 1, 0]\n    - [2, 1, 0]\n    - [3, fast, 0]\n"),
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

TEST(Scenario, IntegerStartsAreCellCentres)
{
    // [1, 1, 0] is cell (1, 1): the robot stands at its centre (1.5, 1.5), clear of the wall around it.
    const fleet::Scenario sc = parse(kTaskList);
    ASSERT_EQ(sc.robotStarts.size(), 1u);
    EXPECT_DOUBLE_EQ(sc.robotStarts[0].x, 1.5);
    EXPECT_DOUBLE_EQ(sc.robotStarts[0].y, 1.5);
    ASSERT_EQ(sc.startFields.size(), 1u);
    EXPECT_EQ(sc.startFields[0], "s.yaml:5: robots.starts[0]");
    EXPECT_EQ(errorOf("robots:\n  starts: [[1.5, 1, 0]]\n"),
              "s.yaml:2: robots.starts[0][0]: expected an integer, got '1.5'");
}

TEST(Scenario, StartsAndTasksOutsideOrInObstaclesAreRefusedAtTheirLine)
{
    // warehouse-20-40-10-2-2's border cell (0, 0) is free on G but not on the inflated grid G~ (radius 0.4).
    const std::string text =
        "map:\n  file: movingai/maps/warehouse-20-40-10-2-2.map\nrobots:\n  starts:\n"
        "    - [1, 1, 0]\n    - [-1, 3, 0]\n";
    expectInputError([&] { fleet::buildWorld(parse(text), 1); },
                     {"s.yaml:6: robots.starts[1]: start (-1, 3) is outside"});
    std::string far = kTaskList;
    far.replace(far.find("[5, 1]"), 6, "[5, 100000]");
    expectInputError([&] { fleet::buildWorld(parse(far), 1); },
                     {"s.yaml:8: tasks.list[0].location: task 4 at (5, 100000) is outside the map"});
}

namespace
{
    const char *kMetric = R"(name: metric
units: metres
map:
  file: ros/warehouse-room.yaml
robots:
  starts:
    - [-0.5, 4.0, 0.5]
    - [-0.5, 3.0, 0.0]
limits: {radius: 0.2, v_max: 0.5, nominal_speed: 0.3, delta_min: 0.45, box: [0.4, 0.3]}
controller: {waypoint_tolerance: 0.01}
tasks:
  list:
    - {id: 0, location: [5.0, 0.0], release: 0, deadline: 500, duration: 1, utility: 1}
)";
}  // namespace

TEST(Scenario, MetresOnAMetricMapAreConvertedOnce)
{
    const fleet::Scenario sc = parse(kMetric);
    EXPECT_TRUE(sc.units.metres);
    EXPECT_DOUBLE_EQ(sc.units.metresPerCell, 0.05);
    EXPECT_NEAR(sc.limits.radius, 4.0, 1e-12);
    EXPECT_NEAR(sc.limits.vMax, 10.0, 1e-12);
    EXPECT_NEAR(sc.limits.nominalSpeed, 6.0, 1e-12);
    EXPECT_NEAR(sc.limits.deltaMin, 9.0, 1e-12);
    EXPECT_NEAR(sc.limits.boxLength, 8.0, 1e-12);
    EXPECT_NEAR(sc.limits.boxWidth, 6.0, 1e-12);
    EXPECT_NEAR(sc.controller.waypointTolerance, 0.2, 1e-12);
    EXPECT_DOUBLE_EQ(sc.limits.omegaMax, 2.0);  // rad/s, not a length
    // Origin (-1, -0.5), 100 rows: (-0.5, 4.0) is column 10, row 99 - 90 = 9; its yaw flips with the y axis.
    ASSERT_EQ(sc.robotStarts.size(), 2u);
    EXPECT_DOUBLE_EQ(sc.robotStarts[0].x, 10.5);
    EXPECT_DOUBLE_EQ(sc.robotStarts[0].y, 9.5);
    EXPECT_DOUBLE_EQ(sc.robotStarts[0].theta, -0.5);
    EXPECT_DOUBLE_EQ(sc.robotStarts[1].y, 29.5);
    // (5, 0) m: column 120, row 99 - 10 = 89.
    ASSERT_EQ(sc.tasks.size(), 1u);
    EXPECT_EQ(sc.tasks[0].cell, (fleet::Cell{120, 89}));
    const std::string note = fleet::describeMap(sc);
    for (const char *part : {"0.05 m/cell", "origin (-1, -0.5) m", "160 x 100 cells", "300 unknown cells made occupied",
                             "radius 0.2 m = 4 cells", "v_max 0.5 m/s = 10 cells/s", "delta_min 0.45 m = 9 cells"})
        EXPECT_NE(note.find(part), std::string::npos) << part << " in " << note;
    const fleet::World w = fleet::buildWorld(sc, 1);
    EXPECT_EQ(w.grid.width(), 160);
    EXPECT_TRUE(w.planning.free({10, 9}));

    // The shipped metric scenario loads and builds the same way.
    const fleet::Scenario shipped =
        fleet::loadScenario(fleet::test::sourcePath("data/scenarios/warehouse-room-metric.yaml"));
    // map.cell_size 0.5: 10 x 10 pixels per cell, 16 x 10 cells; radius 0.2 m = 0.4 cells.
    EXPECT_NEAR(shipped.limits.radius, 0.4, 1e-12);
    EXPECT_NEAR(shipped.limits.deltaMin, 0.8, 1e-12);
    const fleet::World room = fleet::buildWorld(shipped, 1);
    EXPECT_EQ(room.robotCount(), 4);
    EXPECT_EQ(room.grid.width(), 16);
    EXPECT_EQ(room.grid.height(), 10);
    // (-0.25, 3.75) m: column floor(0.75 / 0.5) = 1, row from the bottom floor(4.25 / 0.5) = 8, grid row 1.
    EXPECT_DOUBLE_EQ(shipped.robotStarts[0].x, 1.5);
    EXPECT_DOUBLE_EQ(shipped.robotStarts[0].y, 1.5);
    EXPECT_NE(fleet::describeMap(shipped).find("0.5 m/cell (map.cell_size: 10 x 10 pixels of 0.05 m)"),
              std::string::npos);
}

TEST(Scenario, MetresNeedAMetricMapAndTheirLengths)
{
    EXPECT_EQ(errorOf("units: metres\nmap: {file: movingai/maps/empty-8-8.map}\n")
                  .rfind("s.yaml:1: units: metres need a metric map", 0),
              0u);
    EXPECT_EQ(errorOf("units: metres\n").rfind("s.yaml:1: units: metres need a metric map", 0), 0u);
    EXPECT_EQ(errorOf("units: feet\n"), "s.yaml:1: units: expected one of cells, metres, got 'feet'");
    std::string noRadius = kMetric;
    noRadius.replace(noRadius.find("radius: 0.2, "), 13, "");
    EXPECT_EQ(errorOf(noRadius).rfind("s.yaml:9: limits.radius: required with units: metres", 0), 0u)
        << errorOf(noRadius);
    std::string noLimits = kMetric;
    noLimits.replace(noLimits.find("limits:"), noLimits.find("controller:") - noLimits.find("limits:"), "");
    EXPECT_EQ(errorOf(noLimits).rfind("s.yaml:2: units: metres need the robot's limits.radius", 0), 0u);
    // A metric start inside a rack (x = 1.5 m is column 50, y = 3.5 m row 99 - 80 = 19... the rack spans rows
    // 20-29: y = 3.4 m is row 99 - 78 = 21).
    std::string inRack = kMetric;
    inRack.replace(inRack.find("[-0.5, 3.0, 0.0]"), 16, "[1.5, 3.4, 0.0]");
    expectInputError([&] { fleet::buildWorld(parse(inRack), 1); },
                     {"s.yaml:8: robots.starts[1]: start (50, 21) is inside an obstacle of the inflated grid"});
    EXPECT_EQ(errorOf("map: {file: movingai/maps/empty-8-8.map, unknown: free}\n"),
              "s.yaml:1: map.unknown: applies to a ROS map_server map (map.file naming a .yaml)");
    EXPECT_EQ(errorOf("map: {file: ros/warehouse-room.yaml, unknown: maybe}\n"),
              "s.yaml:1: map.unknown: expected one of occupied, free, got 'maybe'");
}

TEST(Scenario, UnknownRuleReachesTheWorld)
{
    const fleet::Scenario sc = parse("map: {file: ros/warehouse-room.yaml, unknown: free}\nrobots: {count: 2}\n");
    EXPECT_EQ(sc.map.unknown, fleet::UnknownSpace::Free);
    const fleet::World w = fleet::buildWorld(sc, 1);
    EXPECT_FALSE(w.grid.blocked(140, 5));  // the unexplored corner
    EXPECT_NE(fleet::describeMap(sc).find("300 unknown cells made free"), std::string::npos);
    EXPECT_NE(fleet::describeMap(sc).find("lengths in cells: radius 0.4 cells = 0.02 m"), std::string::npos);
    EXPECT_TRUE(
        fleet::buildWorld(parse("map: {file: ros/warehouse-room.yaml}\nrobots: {count: 2}\n"), 1).grid.blocked(140, 5));
}
