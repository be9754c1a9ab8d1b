// The allocator registry and the typed parameters every allocator declares: names, duplicates, the exact set of
// parameters with their types and ranges (written out here, independently of the allocators), set/get round trips,
// and bad values refused with an InputError naming the parameter and listing the known ones.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "allocation/AllocatorRegistry.h"
#include "core/Error.h"
#include "planners/registry/ParamText.h"
#include "tests/support/TestData.h"

namespace
{
    using fleet::allocation::AllocatorRegistry;

    using fleet::test::inputError;

    bool contains(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }

    /** One declared parameter as documented in docs/allocation.md: values it takes and values it refuses. */
    struct Expected
    {
        std::string allocator, param, type;
        std::vector<std::string> good;  ///< each is read back: the same number, or the same int or flag
        std::vector<std::string> bad;
    };

    /** How OMPL prints an int or bool parameter's value. */
    std::string printed(const std::string &type, const std::string &value)
    {
        if (type == "bool")
            return value == "true" || value == "1" ? "1" : "0";
        return std::to_string(std::stoi(value));
    }

    const std::vector<Expected> &expectedParams()
    {
        static const std::vector<Expected> table = {
            {"cbba", "discount_time", "double", {"0", "2.5", "1e6"}, {"-1", "abc", "nan", "inf", "1e7", "", " 1"}},
            {"cbba", "max_iterations", "int", {"1", "7", "1000000"}, {"0", "-3", "1.5", "x", "1000001"}},
            {"cbba", "max_bundle", "int", {"0", "3"}, {"-1", "2.0", "100001"}},
            {"exact", "max_tasks", "int", {"1", "16", "20"}, {"0", "21", "1.5", "many"}},
            {"exact", "time_limit", "double", {"1e-06", "0.5", "3600"}, {"0", "-1", "nan", "inf", "1e7"}},
            {"ratio", "epsilon", "double", {"0.5", "10", "1e-9"}, {"0", "-1", "x", "1e7"}},
            {"ratio", "max_tasks_per_robot", "int", {"0", "1", "4"}, {"-1", "0.5"}},
            {"scoba", "node_budget", "int", {"0", "1", "20000"}, {"-1", "1.5", "1e3", "1000000001"}},
            {"scoba", "state_budget", "int", {"0", "40000"}, {"-1", "x"}},
            {"scoba", "state_cap", "int", {"0", "9", "400000"}, {"-5", "3.0"}},
            {"scoba", "root_state_budget", "int", {"0", "3", "20000"}, {"-1"}},
            {"scoba", "restricted_state_budget", "int", {"0", "3", "20000"}, {"-1", "2.5"}},
            {"scoba", "time_budget", "double", {"0", "0.5", "3600"}, {"-0.1", "nan", "1e7", "0.5s"}},
            {"scoba", "strong_branching", "bool", {"0", "1", "true", "false"}, {"2", "yes", "-1", "on"}},
            {"scoba", "lagrangian_bound", "bool", {"0", "1", "true", "false"}, {"2", "yes", "-1", "on"}},
            {"scoba", "policy_tree", "bool", {"1", "0"}, {"maybe", "10"}},
            {"scoba", "tree_node_cap", "int", {"0", "10000"}, {"-1", "1.5"}},
        };
        return table;
    }
}  // namespace

TEST(AllocatorRegistry, EveryBuiltInAllocatorIsRegistered)
{
    const auto &registry = AllocatorRegistry::instance();
    EXPECT_EQ(registry.names(), (std::vector<std::string>{"cbba", "exact", "nearest", "ratio", "scoba"}));
    for (const std::string &name : registry.names())
    {
        const auto info = registry.info(name);
        EXPECT_FALSE(info.summary.empty()) << name;
        const auto allocator = registry.create({name, {}});
        ASSERT_TRUE(allocator) << name;
        EXPECT_EQ(allocator->name(), name);  // the registered name is the allocator's own
    }
    EXPECT_TRUE(registry.info("exact").oracle);
    EXPECT_FALSE(registry.info("scoba").oracle);
}

TEST(AllocatorRegistry, UnknownNamesListTheChoicesAndNameTheOption)
{
    const auto &registry = AllocatorRegistry::instance();
    EXPECT_EQ(inputError(
                  [&] {
                      registry.create({"nope", {}});
                  }),
              "--allocator: unknown allocator 'nope' (known: cbba, exact, nearest, ratio, scoba)");
    EXPECT_EQ(inputError(
                  [&] {
                      registry.create({"nope", {}}, "--solver");
                  }),
              "--solver: unknown allocator 'nope' (known: cbba, exact, nearest, ratio, scoba)");
    EXPECT_FALSE(registry.contains("nope"));
}

TEST(AllocatorRegistry, DuplicateRegistrationIsRefused)
{
    auto &registry = AllocatorRegistry::instance();
    const std::string before = registry.info("cbba").summary;
    fleet::allocation::AllocatorInfo again{"cbba", "an impostor", 0, false, [] {
                                               return AllocatorRegistry::instance().create({"nearest", {}});
                                           }};
    EXPECT_FALSE(registry.add(again));
    EXPECT_EQ(registry.info("cbba").summary, before);
    EXPECT_EQ(registry.create({"cbba", {}})->name(), "cbba");
    EXPECT_FALSE(registry.add({"", "nameless", 0, false, [] {
                                   return AllocatorRegistry::instance().create({"cbba", {}});
                               }}));
    EXPECT_FALSE(registry.add({"factoryless", "no factory", 0, false, nullptr}));
    EXPECT_FALSE(registry.contains("factoryless"));
}

TEST(AllocatorParams, EachAllocatorDeclaresExactlyTheDocumentedParameters)
{
    for (const std::string &name : AllocatorRegistry::instance().names())
    {
        std::set<std::string> expected;
        for (const Expected &e : expectedParams())
            if (e.allocator == name)
                expected.insert(e.param);
        std::set<std::string> declared;
        const auto allocator = AllocatorRegistry::instance().create({name, {}});
        for (const auto &entry : allocator->params().getParams())
            declared.insert(entry.first);
        EXPECT_EQ(declared, expected) << name;
    }
}

TEST(AllocatorParams, GoodValuesRoundTripThroughTheSpec)
{
    for (const Expected &e : expectedParams())
        for (const std::string &value : e.good)
        {
            const auto allocator = AllocatorRegistry::instance().create({e.allocator, {{e.param, value}}});
            std::string back;
            ASSERT_TRUE(allocator->params().getParam(e.param, back)) << e.allocator << "." << e.param;
            if (e.type == "double")
                EXPECT_EQ(std::stod(back), std::stod(value)) << e.allocator << "." << e.param << " = " << value;
            else
                EXPECT_EQ(back, printed(e.type, value)) << e.allocator << "." << e.param << " = " << value;
        }
}

TEST(AllocatorParams, BadValuesAreRefusedNamingTheParameterAndListingTheKnownOnes)
{
    for (const Expected &e : expectedParams())
    {
        const auto fresh = AllocatorRegistry::instance().create({e.allocator, {}});
        std::string original;
        ASSERT_TRUE(fresh->params().getParam(e.param, original));
        for (const std::string &value : e.bad)
        {
            auto allocator = AllocatorRegistry::instance().create({e.allocator, {}});
            const std::string message =
                inputError([&] { fleet::applyParam(allocator->params(), e.param, value, "--allocator", e.allocator); });
            EXPECT_EQ(message.rfind("--allocator: " + e.allocator + ": parameter '" + e.param + "' ", 0), 0u)
                << e.allocator << "." << e.param << " = '" << value << "': " << message;
            EXPECT_TRUE(contains(message, "got '" + value + "'")) << message;
            for (const Expected &other : expectedParams())
            {
                if (other.allocator == e.allocator)
                {
                    EXPECT_TRUE(contains(message, other.param + " (" + other.type)) << message;
                }
            }
            std::string after;
            ASSERT_TRUE(allocator->params().getParam(e.param, after));
            EXPECT_EQ(after, original) << "a refused value must leave the parameter unchanged";
            // the same through the registry's spec path
            EXPECT_FALSE(inputError(
                             [&] {
                                 AllocatorRegistry::instance().create({e.allocator, {{e.param, value}}});
                             })
                             .empty());
        }
    }
}

TEST(AllocatorParams, UnknownParametersListTheKnownOnes)
{
    EXPECT_EQ(inputError(
                  [] {
                      AllocatorRegistry::instance().create({"exact", {{"max_task", "3"}}}, "--solver");
                  }),
              "--solver: exact has no parameter 'max_task' (exact's parameters: max_tasks (int, 1:1:20), time_limit "
              "(double, 1e-6:1.:1e6))");
    EXPECT_EQ(inputError(
                  [] {
                      AllocatorRegistry::instance().create({"nearest", {{"k", "1"}}});
                  }),
              "--allocator: nearest has no parameter 'k' (nearest's parameters: none)");
}

TEST(AllocatorParams, TheExactOraclesTaskLimitIsItsParameter)
{
    const auto &registry = AllocatorRegistry::instance();
    EXPECT_EQ(fleet::allocation::intParam(*registry.create({"exact", {}}), "max_tasks", 0), 14);
    EXPECT_EQ(fleet::allocation::intParam(*registry.create({"exact", {{"max_tasks", "16"}}}), "max_tasks", 0), 16);
    EXPECT_EQ(fleet::allocation::intParam(*registry.create({"cbba", {}}), "max_tasks", -7), -7);
    EXPECT_EQ(registry.info("scoba").benchTaskLimit, 0);  // budgeted: runs at every size
}
