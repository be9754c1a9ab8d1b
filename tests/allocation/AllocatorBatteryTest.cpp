// The allocator battery: every registered allocator, plugins and allocators added later included, gets the same
// checks by being registered. On random small instances (the test's own generator and brute force, sharing no
// code with the allocation library) its schedules must be feasible when checked from the problem's definition
// (every task at most once, no start before the robot can be there or before the release, on-time services
// inside their windows), its expected utility must not exceed the brute-force optimum, the same problem twice
// must give the same result, a spent call budget must still give feasible schedules, and an instance without
// tasks must plan nothing.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "allocation/AllocatorRegistry.h"
#include "tests/allocation/TestInstances.h"

namespace
{
    using namespace fleet;

    class AllocatorBattery : public ::testing::TestWithParam<std::string>
    {
    protected:
        allocation::AllocationResult allocate(const allocation::AllocationProblem &problem) const
        {
            return allocation::AllocatorRegistry::instance().create({GetParam(), {}})->allocate(problem);
        }
    };

    /** Checks one result against the instance it came from; returns the number of on-time services. */
    int checkSchedules(const test::TinyInstance &in, const allocation::AllocationResult &r, const std::string &what)
    {
        EXPECT_EQ(r.assignments.size(), in.robots.size()) << what;
        std::set<int> taken;
        int onTime = 0;
        for (std::size_t k = 0; k < r.assignments.size(); ++k)
        {
            const auto &a = r.assignments[k];
            EXPECT_EQ(a.robot, static_cast<int>(k)) << what << ": assignments in ascending robot id";
            if (a.robot < 0 || a.robot >= static_cast<int>(in.robots.size()))
                continue;
            const auto i = static_cast<std::size_t>(a.robot);
            double free = in.robots[i].ready;
            int at = -1;  // -1: the robot's start
            for (const allocation::PlannedTask &p : a.plan)
            {
                EXPECT_TRUE(p.task >= 0 && p.task < static_cast<int>(in.tasks.size())) << what;
                if (p.task < 0 || p.task >= static_cast<int>(in.tasks.size()))
                    continue;
                EXPECT_TRUE(taken.insert(p.task).second) << what << ": task " << p.task << " planned twice";
                if (!p.onTime)
                    continue;  // attempted late (rules without feasibility reasoning): it earns nothing
                const auto j = static_cast<std::size_t>(p.task);
                const test::TinyTask &t = in.tasks[j];
                const double travel = at < 0 ? in.rt(i, j) : in.tt(static_cast<std::size_t>(at), j);
                EXPECT_GE(p.start, free + travel - 1e-9) << what << ": robot " << i << " cannot reach task " << j;
                EXPECT_GE(p.start, t.release - 1e-9) << what << ": task " << j << " started before its release";
                EXPECT_NEAR(p.finish, p.start + t.duration, 1e-9) << what << ": task " << j;
                EXPECT_LE(p.finish, t.deadline + 1e-9) << what << ": task " << j << " finished after its deadline";
                free = p.finish;
                at = p.task;
                ++onTime;
            }
        }
        return onTime;
    }
}  // namespace

TEST_P(AllocatorBattery, FeasibleSchedulesNeverAboveTheOptimum)
{
    std::mt19937_64 rng(20261217);
    int services = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
        const test::TinyInstance in =
            test::randomInstance(rng, 1 + trial % 3, 2 + trial % 4, test::Model::Deterministic);
        const auto result = allocate(test::toProblem(in));
        const std::string what = GetParam() + ", trial " + std::to_string(trial);
        services += checkSchedules(in, result, what);
        EXPECT_LE(result.expectedUtility, test::brutePartitionValue(in) + 1e-6) << what;
        EXPECT_GE(result.expectedUtility, 0.0) << what;
    }
    EXPECT_GT(services, 0) << GetParam() << " planned no on-time service on 40 instances";
}

TEST_P(AllocatorBattery, SameProblemSameResult)
{
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 10; ++trial)
    {
        const auto problem = test::toProblem(test::randomInstance(rng, 2, 5, test::Model::DiscreteTravel));
        const auto a = allocate(problem), b = allocate(problem);
        EXPECT_EQ(a.expectedUtility, b.expectedUtility) << trial;
        ASSERT_EQ(a.assignments.size(), b.assignments.size());
        for (std::size_t k = 0; k < a.assignments.size(); ++k)
        {
            ASSERT_EQ(a.assignments[k].plan.size(), b.assignments[k].plan.size()) << trial;
            for (std::size_t e = 0; e < a.assignments[k].plan.size(); ++e)
            {
                EXPECT_EQ(a.assignments[k].plan[e].task, b.assignments[k].plan[e].task) << trial;
                EXPECT_EQ(a.assignments[k].plan[e].start, b.assignments[k].plan[e].start) << trial;
            }
        }
    }
}

TEST_P(AllocatorBattery, ASpentCallBudgetStillGivesFeasibleSchedules)
{
    // A caller's wall-clock bound spent before the call starts: an allocator that can stop early does (and says
    // so by budgetExhausted unless it finished first), and what it returns is still a feasible plan. One that
    // cannot stop says so (setCallBudget returns false) and answers in full.
    std::mt19937_64 rng(515);
    for (int trial = 0; trial < 15; ++trial)
    {
        const test::TinyInstance in =
            test::randomInstance(rng, 2 + trial % 2, 3 + trial % 3, test::Model::Deterministic);
        const auto allocator = allocation::AllocatorRegistry::instance().create({GetParam(), {}});
        const bool bounded = allocator->setCallBudget(1e-9);
        const auto result = allocator->allocate(test::toProblem(in));
        const std::string what =
            GetParam() + (bounded ? " (bounded)" : " (one pass)") + ", trial " + std::to_string(trial);
        checkSchedules(in, result, what);
        EXPECT_LE(result.expectedUtility, test::brutePartitionValue(in) + 1e-6) << what;
        if (!bounded)
        {
            EXPECT_EQ(result.expectedUtility, allocate(test::toProblem(in)).expectedUtility) << what;
        }
    }
}

TEST_P(AllocatorBattery, NoTasksPlansNothing)
{
    std::mt19937_64 rng(3);
    test::TinyInstance in = test::randomInstance(rng, 3, 2, test::Model::Deterministic);
    in.tasks.clear();
    for (auto &row : in.p)
        row.clear();
    const auto result = allocate(test::toProblem(in));
    EXPECT_EQ(result.expectedUtility, 0.0);
    for (const auto &a : result.assignments)
        EXPECT_TRUE(a.plan.empty());
}

INSTANTIATE_TEST_SUITE_P(Registry, AllocatorBattery,
                         ::testing::ValuesIn(allocation::AllocatorRegistry::instance().names()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
