// The instance YAML reader: the example file, and errors naming file, line and field.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "allocation/io/InstanceYaml.h"
#include "core/Error.h"
#include "tests/support/TestData.h"

using namespace fleet;
using namespace fleet::allocation;

namespace
{
    const char *kGood = R"(robots:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [1, 0], ready: 3}
tasks:
  - {id: 10, location: [0, 1], release: 0, deadline: 9, duration: 2, utility: 1, success: 0.5}
  - {id: 11, location: [1, 1], release: 1, deadline: 9, duration: 2, utility: 2}
travel:
  robot_to_task: [[1, 2], [2, 1]]
  task_to_task: [[0, 1], [1, 0]]
)";

    std::string errorOf(const std::string &text)
    {
        try
        {
            parseInstance(text, "x.yaml", ".");
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }

    std::string replace(std::string s, const std::string &from, const std::string &to)
    {
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return s.replace(at, from.size(), to);
    }
}  // namespace

TEST(InstanceYaml, ReadsAValidInstance)
{
    const auto p = parseInstance(kGood, "x.yaml", ".");
    ASSERT_EQ(p.robotCount(), 2u);
    ASSERT_EQ(p.taskCount(), 2u);
    EXPECT_EQ(p.robot(1).ready, 3.0);
    EXPECT_EQ(p.task(1).success, 1.0);  // default
    EXPECT_EQ(p.robotToTask(1, 0), 2.0);
    EXPECT_TRUE(p.model().isDeterministic());
}

TEST(InstanceYaml, ReadsTheExampleFile)
{
    const auto p = readInstance(test::sourcePath("data/allocation/example.yaml"));
    EXPECT_EQ(p.robotCount(), 3u);
    EXPECT_EQ(p.taskCount(), 8u);
    EXPECT_EQ(p.model().outcomes().size(), 3u);
    EXPECT_EQ(p.failureDuration(static_cast<std::size_t>(p.taskIndex(3))), 2.0);
    EXPECT_TRUE(p.metric());
}

TEST(InstanceYaml, ErrorsNameFileLineAndField)
{
    EXPECT_EQ(errorOf(replace(kGood, "duration: 2, utility: 1", "duration: -2, utility: 1")),
              "x.yaml:5: tasks[0].duration: must be in [0, 1e+09], got -2");
    EXPECT_EQ(errorOf(replace(kGood, "release: 1, deadline: 9", "release: 10, deadline: 9")),
              "x.yaml:6: tasks[1].deadline: deadline before release");
    EXPECT_EQ(errorOf(replace(kGood, "{id: 11,", "{id: 10,")), "x.yaml:6: tasks[1].id: duplicate task id 10");
    EXPECT_EQ(errorOf(replace(kGood, "{id: 2, start", "{id: 1, start")),
              "x.yaml:3: robots[1].id: duplicate robot id 1");
    EXPECT_EQ(errorOf(replace(kGood, "[[1, 2], [2, 1]]", "[[1, 2]]")),
              "x.yaml:8: travel.robot_to_task: expected 2 rows, got 1");
    EXPECT_EQ(errorOf(replace(kGood, "[[0, 1], [1, 0]]", "[[0, 1], [1]]")),
              "x.yaml:9: travel.task_to_task[1]: expected a list of 2 numbers, got 1");
    EXPECT_EQ(errorOf(replace(kGood, "utility: 2}", "utility: 2, colour: red}")),
              "x.yaml:6: tasks[1].colour: unknown field (known: id, location, release, deadline, duration, utility, "
              "success, failure_duration)");
    EXPECT_EQ(errorOf(std::string(kGood) + "success_overrides:\n  - {robot: 7, task: 10, success: 0.5}\n"),
              "x.yaml:11: success_overrides[0].robot: unknown robot id");
    EXPECT_EQ(errorOf(std::string(kGood) + "success_overrides:\n  - {robot: 1, task: 12, success: 0.5}\n"),
              "x.yaml:11: success_overrides[0].task: unknown task id");
    EXPECT_EQ(
        errorOf(replace(kGood, "deadline: 9, duration: 2, utility: 1", "deadline: nine, duration: 2, utility: 1")),
        "x.yaml:5: tasks[0].deadline: expected a number, got 'nine'");
    EXPECT_NE(errorOf(std::string(kGood) + "uncertainty:\n  model: discrete\n  outcomes:\n    - {probability: 0.5, "
                                           "scale: 1}\n")
                  .find("sum"),
              std::string::npos);
    EXPECT_NE(errorOf("robots: [").find("x.yaml:"), std::string::npos);
}

TEST(InstanceYaml, WrongYamlTypesAreInputErrorsAtTheirField)
{
    // A list, a mapping or a scalar where another is expected: located as file:line: field: problem.
    EXPECT_EQ(errorOf(replace(kGood, "{id: 1, start: [0, 0]}", "{id: [1], start: [0, 0]}")),
              "x.yaml:2: robots[0].id: expected an integer or a name, got a list");
    EXPECT_EQ(errorOf(replace(kGood, "{id: 1, start: [0, 0]}", "{id: 1, start: {x: 0, y: 0}}")),
              "x.yaml:2: robots[0].start: expected a list of 2 integers, got a mapping");
    EXPECT_EQ(errorOf(replace(kGood, "start: [1, 0]", "start: [1.5, 0]")),
              "x.yaml:3: robots[1].start[0]: expected an integer, got '1.5'");
    EXPECT_EQ(errorOf(replace(kGood, "utility: 2}", "utility: [2]}")),
              "x.yaml:6: tasks[1].utility: expected a number, got a list");
    EXPECT_EQ(errorOf(replace(kGood, "robot_to_task: [[1, 2], [2, 1]]", "robot_to_task: 5")),
              "x.yaml:8: travel.robot_to_task: expected a list, got '5'");
    EXPECT_EQ(errorOf(replace(kGood, "[[0, 1], [1, 0]]", "[[0, 1], [1, -1]]")),
              "x.yaml:9: travel.task_to_task[1][1]: must be in [0, 1e+09], got -1");
    EXPECT_EQ(errorOf(std::string("now: [1]\n") + kGood), "x.yaml:1: now: expected a number, got a list");
    EXPECT_EQ(errorOf(std::string(kGood) + "uncertainty: {model: [discrete]}\n"),
              "x.yaml:10: uncertainty.model: expected one of deterministic, discrete, got a list");
    EXPECT_EQ(errorOf(std::string(kGood) + "uncertainty: {model: lognormal}\n"),
              "x.yaml:10: uncertainty.model: expected one of deterministic, discrete, got 'lognormal'");
    EXPECT_EQ(errorOf(std::string(kGood) + "success_overrides: {robot: 1}\n"),
              "x.yaml:10: success_overrides: expected a list, got a mapping");
    EXPECT_EQ(errorOf("- 1\n- 2\n"), "x.yaml:1: expected a mapping, got a list");
    EXPECT_EQ(errorOf(replace(kGood, "robots:\n  - {id: 1, start: [0, 0]}\n  - {id: 2, start: [1, 0], ready: 3}\n",
                              "robots: {id: 1}\n")),
              "x.yaml:1: robots: expected a non-empty list, got a mapping");
    EXPECT_EQ(errorOf(replace(kGood, "{id: 2, start: [1, 0], ready: 3}", "{id: 2, ready: 3}")),
              "x.yaml:3: robots[1].start: missing required field");
    // The model's own check (probabilities sum to 1) is reported at the outcomes list.
    EXPECT_EQ(errorOf(std::string(kGood) + "uncertainty:\n  model: discrete\n  outcomes:\n    - {probability: 0.5, "
                                           "scale: 1}\n"),
              "x.yaml:13: uncertainty.outcomes: probabilities sum to 0.500000, not 1");
}

TEST(InstanceYaml, NamedIdsKeepTheirTextAndRoundTrip)
{
    // Names and integers mixed; the names come back as given, through the parser and through writeInstance.
    const std::string text = replace(replace(kGood, "{id: 1, start", "{id: r0, start"), "{id: 11,", "{id: \"t 3\",");
    const AllocationProblem p = parseInstance(text, "x.yaml", ".");
    ASSERT_EQ(p.robotCount(), 2u);
    std::set<std::string> robots{p.robotName(0), p.robotName(1)}, tasks{p.taskName(0), p.taskName(1)};
    EXPECT_EQ(robots, (std::set<std::string>{"r0", "2"}));
    EXPECT_EQ(tasks, (std::set<std::string>{"t 3", "10"}));
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(p.robotNamed(i), p.robotName(i) == "r0");
    const AllocationProblem back = parseInstance(writeInstance(p), "y.yaml", ".");
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_EQ(back.robotName(i), p.robotName(i));
        EXPECT_EQ(back.robotNamed(i), p.robotNamed(i));
        EXPECT_EQ(back.robot(i).ready, p.robot(i).ready);
        for (std::size_t j = 0; j < 2; ++j)
            EXPECT_EQ(back.robotToTask(i, j), p.robotToTask(i, j));
    }
    for (std::size_t j = 0; j < 2; ++j)
    {
        EXPECT_EQ(back.taskName(j), p.taskName(j));
        EXPECT_EQ(back.task(j).deadline, p.task(j).deadline);
        EXPECT_EQ(back.success(0, j), p.success(0, j));
    }
}

TEST(InstanceYaml, DuplicateNamedIdsAreErrors)
{
    EXPECT_EQ(errorOf(replace(replace(kGood, "{id: 1, start", "{id: a, start"), "{id: 2, start", "{id: a, start")),
              "x.yaml:3: robots[1].id: duplicate robot id a");
    // a quoted "10" is the same id as the integer 10 (outputs could not tell them apart)
    EXPECT_EQ(errorOf(replace(kGood, "{id: 11,", "{id: \"10\",")), "x.yaml:6: tasks[1].id: duplicate task id 10");
    EXPECT_EQ(errorOf(replace(kGood, "{id: 11,", "{id: '',")), "x.yaml:6: tasks[1].id: an id must not be empty");
}

TEST(InstanceYaml, UnknownNamedIdInOverridesIsAnError)
{
    const std::string text = std::string(kGood) + "success_overrides:\n  - {robot: r9, task: 10, success: 0.5}\n";
    EXPECT_EQ(errorOf(text), "x.yaml:11: success_overrides[0].robot: unknown robot id");
}

TEST(InstanceYaml, DevicesAndFoldersAreRefusedByName)
{
    for (const auto &[path, kind] :
         std::vector<std::pair<std::string, std::string>>{{"/dev/zero", "a character device"}, {"/", "a directory"}})
    {
        std::string message;
        try
        {
            readInstance(path);
        }
        catch (const InputError &e)
        {
            message = e.what();
        }
        EXPECT_EQ(message, path + ": cannot read instance file: " + kind + ", not a regular file");
    }
}

TEST(InstanceYaml, MapOfTheWrongTypeIsAnErrorAtItsField)
{
    const std::string text = R"(robots:
  - {id: 1, start: [0, 0]}
tasks:
  - {id: 1, location: [0, 1], release: 0, deadline: 9, duration: 1, utility: 1}
travel: {map: [1, 2], speed: 1}
)";
    EXPECT_EQ(errorOf(text), "x.yaml:5: travel.map: expected a string, got a list");
}
