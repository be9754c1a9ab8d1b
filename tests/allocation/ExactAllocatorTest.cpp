// ExactAllocator against exhaustive enumeration of assignments and service orders (deterministic model).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "allocation/ExactAllocator.h"
#include "planners/registry/ParamText.h"
#include "core/Error.h"
#include "tests/allocation/TestInstances.h"

using namespace fleet;
using namespace fleet::allocation;

namespace
{
    /** Value of serving \e order in that order (nominal travel), or -1 if some task misses its window. */
    double orderValue(const test::TinyInstance &in, std::size_t robot, const std::vector<int> &order)
    {
        double t = in.robots[robot].ready, v = 0.0;
        int at = -1;
        for (int j : order)
        {
            const auto &task = in.tasks[static_cast<std::size_t>(j)];
            const double leg = at < 0 ? in.rt(robot, static_cast<std::size_t>(j))
                                      : in.tt(static_cast<std::size_t>(at), static_cast<std::size_t>(j));
            const double start = std::max(task.release, t + leg);
            if (start + task.duration > task.deadline)
                return -1.0;
            t = start + task.duration;
            v += in.p[robot][static_cast<std::size_t>(j)] * task.utility;
            at = j;
        }
        return v;
    }

    /** best[S]: the value of S if some order of exactly S is feasible, else -1; by trying every permutation. */
    std::vector<double> enumerateSubsets(const test::TinyInstance &in, std::size_t robot)
    {
        const std::size_t m = in.tasks.size();
        std::vector<double> best(std::size_t{1} << m, -1.0);
        best[0] = 0.0;
        for (unsigned s = 1; s < (1u << m); ++s)
        {
            std::vector<int> order;
            for (std::size_t j = 0; j < m; ++j)
                if (s >> j & 1u)
                    order.push_back(static_cast<int>(j));
            do
                best[s] = std::max(best[s], orderValue(in, robot, order));
            while (std::next_permutation(order.begin(), order.end()));
        }
        return best;
    }

    double enumerateOptimum(const test::TinyInstance &in)
    {
        const std::size_t n = in.robots.size(), m = in.tasks.size();
        std::vector<std::vector<double>> best;
        for (std::size_t i = 0; i < n; ++i)
            best.push_back(enumerateSubsets(in, i));
        double optimum = 0.0;
        std::vector<std::size_t> owner(m, 0);
        while (true)
        {
            std::vector<unsigned> sets(n, 0u);
            for (std::size_t j = 0; j < m; ++j)
                if (owner[j] > 0)
                    sets[owner[j] - 1] |= 1u << j;
            double total = 0.0;
            bool ok = true;
            for (std::size_t i = 0; i < n && ok; ++i)
            {
                ok = best[i][sets[i]] >= 0.0;
                total += best[i][sets[i]];
            }
            if (ok)
                optimum = std::max(optimum, total);
            std::size_t k = 0;
            while (k < m && ++owner[k] > n)
                owner[k++] = 0;
            if (k == m)
                break;
        }
        return optimum;
    }
}  // namespace

TEST(ExactAllocator, EqualsExhaustiveEnumeration)
{
    std::mt19937_64 rng(31);
    for (int k = 0; k < 400; ++k)
    {
        const int robots = std::uniform_int_distribution<int>(1, 3)(rng);
        const int tasks = std::uniform_int_distribution<int>(1, 6)(rng);
        const auto in = test::randomInstance(rng, robots, tasks, test::Model::Deterministic);
        const AllocationProblem problem = test::toProblem(in);
        ExactAllocator exact;
        const AllocationResult r = exact.allocate(problem);
        ASSERT_NEAR(r.expectedUtility, enumerateOptimum(in), 1e-9) << "instance " << k;
        EXPECT_TRUE(r.certified);
        // The returned routes are feasible, disjoint and worth what is reported.
        std::vector<int> seen;
        double total = 0.0;
        for (std::size_t i = 0; i < r.assignments.size(); ++i)
        {
            std::vector<int> order;
            for (const auto &e : r.assignments[i].plan)
            {
                EXPECT_TRUE(e.onTime);
                EXPECT_EQ(std::count(seen.begin(), seen.end(), e.task), 0);
                seen.push_back(e.task);
                order.push_back(e.task);  // ids equal indices in these instances
            }
            const double v = orderValue(in, i, order);
            ASSERT_GE(v, 0.0);
            total += v;
        }
        EXPECT_NEAR(total, r.expectedUtility, 1e-9);
    }
}

TEST(ExactAllocator, SubsetTableMatchesPermutations)
{
    std::mt19937_64 rng(32);
    for (int k = 0; k < 200; ++k)
    {
        const auto in = test::randomInstance(rng, 1, 6, test::Model::Deterministic);
        const AllocationProblem problem = test::toProblem(in);
        const auto table = ExactAllocator::robotSubsetValues(problem, 0);
        const auto brute = enumerateSubsets(in, 0);
        for (std::size_t s = 0; s < table.size(); ++s)
            EXPECT_NEAR(table[s], std::max(0.0, brute[s]), 1e-12) << "subset " << s;
    }
}

TEST(ExactAllocator, RefusesLargeInstances)
{
    std::mt19937_64 rng(33);
    const AllocationProblem problem = test::toProblem(test::randomInstance(rng, 1, 15, test::Model::Deterministic));
    ExactAllocator exact;
    EXPECT_THROW(exact.allocate(problem), InputError);
}

TEST(ExactAllocator, UncertainModelIsNotCertified)
{
    std::mt19937_64 rng(34);
    const AllocationProblem problem = test::toProblem(test::randomInstance(rng, 2, 5, test::Model::DiscreteTravel));
    ExactAllocator exact;
    const auto r = exact.allocate(problem);
    EXPECT_FALSE(r.certified);
    EXPECT_FALSE(r.note.empty());
}

TEST(ExactAllocator, ATinyTimeLimitIsReportedNotClaimedOptimal)
{
    std::mt19937_64 rng(1601);
    const auto in = test::randomInstance(rng, 3, 12, test::Model::Deterministic);
    const AllocationProblem problem = test::toProblem(in);
    ExactAllocator exact;
    fleet::applyParam(exact.params(), "time_limit", "1e-6", "test", "exact");
    const AllocationResult r = exact.allocate(problem);
    EXPECT_FALSE(r.certified);
    EXPECT_TRUE(r.budgetExhausted);
    EXPECT_NE(r.note.find("time_limit"), std::string::npos) << r.note;
    EXPECT_EQ(r.expectedUtility, 0.0);
    // with its default limit the same instance is solved and certified
    EXPECT_TRUE(ExactAllocator().allocate(problem).certified);
}
