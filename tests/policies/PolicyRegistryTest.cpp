// The policy registry: the named presets, coordinated policies composed from any registered allocator and joint
// planner, and the errors for unknown or unsuitable components.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "allocation/policies/CoordinatedPolicy.h"
#include "allocation/policies/CoordinatedPresets.h"
#include "allocation/policies/Policy.h"
#include "core/Error.h"
#include "core/World.h"
#include "tests/support/TestData.h"

namespace
{
    using fleet::test::inputError;

    fleet::PolicyOptions options(const std::string &allocator, const std::string &planner)
    {
        fleet::PolicyOptions o;
        if (!allocator.empty())
            o.allocator = fleet::parseComponentSpec(allocator, "--allocator");
        if (!planner.empty())
            o.planner = fleet::parseComponentSpec(planner, "--planner");
        return o;
    }

    const fleet::CoordinatedPolicy &coordinated(const std::unique_ptr<fleet::Coordinator> &policy)
    {
        const auto *c = dynamic_cast<const fleet::CoordinatedPolicy *>(policy.get());
        if (c == nullptr)
            throw std::logic_error("not a CoordinatedPolicy: " + policy->name());
        return *c;
    }
}  // namespace

TEST(PolicyRegistry, TheNamedPoliciesAreRegisteredWithTheirComponents)
{
    const auto &registry = fleet::PolicyRegistry::instance();
    EXPECT_EQ(registry.names(),
              (std::vector<std::string>{"greedy", "greedy-feasible", "rl", "scoba-cbs", "scoba-ratio-cbs"}));
    EXPECT_EQ(fleet::toString(registry.info("scoba-cbs").allocator), "scoba");
    EXPECT_EQ(fleet::toString(registry.info("scoba-cbs").planner), "PMCBS");
    EXPECT_EQ(fleet::toString(registry.info("scoba-ratio-cbs").allocator), "ratio");
    EXPECT_EQ(fleet::toString(registry.info("scoba-ratio-cbs").planner), "PMCBS");
    EXPECT_TRUE(registry.info("greedy").allocator.empty());
    EXPECT_TRUE(registry.info("greedy").planner.empty());
    EXPECT_TRUE(registry.info("rl").planner.empty());
    for (const std::string &name : registry.names())
        EXPECT_FALSE(registry.info(name).summary.empty()) << name;
}

TEST(PolicyRegistry, PresetsBuildTheirAllocatorAndPlanner)
{
    const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), 1);
    const auto policy = fleet::makePolicy("scoba-ratio-cbs", w);
    EXPECT_EQ(policy->name(), "scoba-ratio-cbs");
    EXPECT_EQ(coordinated(policy).allocator().name(), "ratio");
    EXPECT_EQ(coordinated(policy).plannerName(), "PMCBS");
    EXPECT_EQ(fleet::makePolicy("greedy", w)->name(), "greedy");
}

TEST(PolicyRegistry, UnknownNamesAndDuplicatesAreRefused)
{
    const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), 1);
    EXPECT_EQ(inputError([&] { fleet::makePolicy("nope", w); }),
              "--policy: unknown policy 'nope' (known: greedy, greedy-feasible, rl, scoba-cbs, scoba-ratio-cbs)");
    auto &registry = fleet::PolicyRegistry::instance();
    EXPECT_FALSE(registry.add({"greedy", "an impostor", {}, {}, [](const fleet::World &, const fleet::PolicyOptions &) {
                                   return fleet::makeCoordinatedPolicy({});
                               }}));
    EXPECT_EQ(fleet::makePolicy("greedy", w)->name(), "greedy");
}

TEST(CoordinatedPolicy, AnyAllocatorWithAnyJointPlanner)
{
    const auto policy = fleet::makeCoordinatedPolicy(options("cbba", "ECBS"));
    EXPECT_EQ(policy->name(), "cbba+ECBS");
    EXPECT_EQ(coordinated(policy).allocator().name(), "cbba");
    EXPECT_EQ(coordinated(policy).plannerName(), "ECBS");
    EXPECT_TRUE(coordinated(policy).plannerParams().empty());
}

TEST(CoordinatedPolicy, ComponentParametersReachTheAllocatorAndAreKeptForThePlanner)
{
    const auto policy = fleet::makeCoordinatedPolicy(options("cbba:max_iterations=7", "ECBS:w=1.5"));
    EXPECT_EQ(policy->name(), "cbba:max_iterations=7+ECBS:w=1.5");
    std::string iterations;
    ASSERT_TRUE(coordinated(policy).allocator().params().getParam("max_iterations", iterations));
    EXPECT_EQ(iterations, "7");
    EXPECT_EQ(coordinated(policy).plannerParams(), (std::map<std::string, std::string>{{"w", "1.5"}}));
}

TEST(CoordinatedPolicy, MissingComponentsAreTheScobaCbsPresets)
{
    EXPECT_EQ(fleet::makeCoordinatedPolicy(options("", "CBS"))->name(), "scoba+CBS");
    EXPECT_EQ(fleet::makeCoordinatedPolicy(options("nearest", ""))->name(), "nearest+PMCBS");
    const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), 1);
    const auto overridden = fleet::makePolicy("scoba-ratio-cbs", w, options("", "PrioritizedPlanning"));
    EXPECT_EQ(overridden->name(), "ratio+PrioritizedPlanning");
    EXPECT_EQ(coordinated(overridden).allocator().name(), "ratio");
}

TEST(CoordinatedPolicy, UnknownOrUnsuitableComponentsListTheChoices)
{
    EXPECT_EQ(inputError([] { fleet::makeCoordinatedPolicy(options("nope", "")); }),
              "--allocator: unknown allocator 'nope' (known: cbba, exact, nearest, ratio, scoba)");
    const std::string nonexistent = inputError([] { fleet::makeCoordinatedPolicy(options("", "Nonexistent")); });
    EXPECT_EQ(nonexistent.rfind("--planner: unknown planner 'Nonexistent' (joint planners: ", 0), 0u) << nonexistent;
    for (const std::string joint : {"CBS", "ECBS", "PMCBS", "PrioritizedPlanning"})
        EXPECT_NE(nonexistent.find(joint), std::string::npos) << nonexistent;
    const std::string single = inputError([] { fleet::makeCoordinatedPolicy(options("", "GridAStar")); });
    EXPECT_EQ(single.rfind("--planner: GridAStar is a single-agent planner; a whole fleet needs a joint planner (", 0),
              0u)
        << single;
    EXPECT_EQ(single.find("SpaceTimeAStar"), std::string::npos) << single;
    const std::string badParam = inputError([] { fleet::makeCoordinatedPolicy(options("", "ECBS:weight=2")); });
    EXPECT_EQ(badParam.rfind("--planner: ECBS has no parameter 'weight' (ECBS's parameters: ", 0), 0u) << badParam;
    const std::string badValue = inputError([] { fleet::makeCoordinatedPolicy(options("cbba:max_bundle=-1", "")); });
    EXPECT_EQ(badValue.rfind("--allocator: cbba: parameter 'max_bundle' must be in [0, 100000], got '-1'", 0), 0u)
        << badValue;
}

TEST(PolicyRegistry, AComponentForAPolicyThatTakesNoneIsAnError)
{
    const fleet::World w = fleet::buildWorld(fleet::defaultScenario(), 1);
    EXPECT_EQ(inputError([&] { fleet::makePolicy("greedy", w, options("", "ECBS")); }),
              "--planner: policy 'greedy' does not use a joint planner, so 'ECBS' cannot apply (policies that do: "
              "scoba-cbs, scoba-ratio-cbs)");
    EXPECT_EQ(inputError([&] { fleet::makePolicy("rl", w, options("cbba", "")); }),
              "--allocator: policy 'rl' does not use an allocator, so 'cbba' cannot apply (policies that do: "
              "scoba-cbs, scoba-ratio-cbs)");
}
