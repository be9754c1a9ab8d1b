// ScobaAllocator against an independent brute-force expectimax + partition enumeration, against the exact oracle
// in the deterministic limit, on the counterexamples of docs/scoba.md §5-§7, and on its invariants.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "allocation/CbbaAllocator.h"
#include "allocation/ExactAllocator.h"
#include "allocation/InstanceGenerator.h"
#include "allocation/ScobaAllocator.h"
#include "allocation/scoba/PolicySearch.h"
#include "planners/registry/ParamText.h"
#include "tests/allocation/TestInstances.h"

using namespace fleet;
using namespace fleet::allocation;
using fleet::test::Model;

namespace
{
    Task task(int id, double release, double deadline, double duration, double utility = 1.0, double success = 1.0)
    {
        Task t;
        t.id = id;
        t.release = release;
        t.deadline = deadline;
        t.duration = duration;
        t.utility = utility;
        t.success = success;
        return t;
    }

    /** All travel times zero: every task at the same place (SCoBA.jl's event format maps onto this). */
    AllocationProblem colocated(std::size_t robots, std::vector<Task> tasks)
    {
        std::vector<RobotStart> r;
        for (std::size_t i = 0; i < robots; ++i)
            r.push_back({static_cast<int>(i + 1), {0, 0}, 0.0});
        const std::size_t m = tasks.size();
        return AllocationProblem(r, std::move(tasks), std::vector<std::vector<double>>(robots, std::vector<double>(m)),
                                 std::vector<std::vector<double>>(m, std::vector<double>(m)));
    }

    /** Points on a line: travel = |x_a - x_b|. */
    AllocationProblem onLine(const std::vector<double> &robotX, const std::vector<double> &taskX,
                             std::vector<Task> tasks)
    {
        std::vector<RobotStart> r;
        std::vector<std::vector<double>> rt, tt;
        for (std::size_t i = 0; i < robotX.size(); ++i)
        {
            r.push_back({static_cast<int>(i + 1), {0, 0}, 0.0});
            rt.emplace_back();
            for (double x : taskX)
                rt.back().push_back(std::abs(robotX[i] - x));
        }
        for (double a : taskX)
        {
            tt.emplace_back();
            for (double b : taskX)
                tt.back().push_back(std::abs(a - b));
        }
        return AllocationProblem(r, std::move(tasks), rt, tt);
    }

    double scobaValue(const AllocationProblem &p)
    {
        ScobaAllocator a;
        return a.allocate(p).expectedUtility;
    }

    void expectConflictFree(const AllocationProblem &problem, const AllocationResult &r)
    {
        // Disjoint USED sets: no task appears on two robots' policy trees.
        ScobaAllocator withTrees;
        (void)withTrees;
        std::vector<int> seen;
        for (const auto &tree : r.policyTrees)
        {
            std::vector<int> mine;
            for (const auto &node : tree.nodes)
                if (node.task >= 0)
                    mine.push_back(node.task);
            std::sort(mine.begin(), mine.end());
            mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
            for (int t : mine)
                EXPECT_EQ(std::count(seen.begin(), seen.end(), t), 0) << "task " << t << " on two policies";
            seen.insert(seen.end(), mine.begin(), mine.end());
        }
        (void)problem;
    }

    void randomAgainstBrute(Model model, std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        int instances = 0;
        for (int k = 0; k < 1000; ++k)
        {
            const int robots = std::uniform_int_distribution<int>(1, 3)(rng);
            const int tasks = std::uniform_int_distribution<int>(1, robots == 3 ? 6 : 7)(rng);
            const auto in = test::randomInstance(rng, robots, tasks, model);
            const AllocationProblem problem = test::toProblem(in);
            ScobaAllocator allocator;
            allocator.setPolicyTrees(true);
            const AllocationResult r = allocator.allocate(problem);
            const double oracle = test::brutePartitionValue(in);
            ASSERT_NEAR(r.expectedUtility, oracle, 1e-9) << "instance " << k << " seed " << seed;
            ASSERT_TRUE(r.certified);
            // the Lagrangian bound is reported and never below the optimum
            EXPECT_GE(r.upperBound, oracle - 1e-9) << "instance " << k << " seed " << seed;
            EXPECT_EQ(r.gapBound, 0.0);
            if (k % 4 == 0)
            {
                // Lagrangian pruning (and CBBA's plan certified by the bound, without trees) never changes the
                // value of the exact answer: the search alone, and without policy trees, both equal the oracle.
                ScobaAllocator alone, noTrees;
                fleet::applyParam(alone.params(), "lagrangian_bound", "0", "test", "scoba");
                const AllocationResult a = alone.allocate(problem), b = noTrees.allocate(problem);
                EXPECT_TRUE(a.certified && b.certified) << "instance " << k << " seed " << seed;
                EXPECT_NEAR(a.expectedUtility, oracle, 1e-9) << "instance " << k << " seed " << seed;
                EXPECT_NEAR(b.expectedUtility, oracle, 1e-9) << "instance " << k << " seed " << seed;
                expectConflictFree(problem, b);
            }
            double sum = 0.0;
            for (const auto &a : r.assignments)
                sum += a.expectedUtility;
            EXPECT_NEAR(sum, r.expectedUtility, 1e-12);
            expectConflictFree(problem, r);
            ++instances;
        }
        EXPECT_EQ(instances, 1000);
    }

    /** Value of a policy tree recomputed from its branches (shares no code with the search's backup). */
    double treeValue(const PolicyTree &tree, int node, const AllocationProblem &p)
    {
        if (node < 0)
            return 0.0;
        const PolicyNode &n = tree.nodes[static_cast<std::size_t>(node)];
        double v = 0.0;
        for (const auto &b : n.branches)
            v += b.probability * ((b.success ? p.task(static_cast<std::size_t>(p.taskIndex(n.task))).utility : 0.0) +
                                  treeValue(tree, b.next, p));
        return v;
    }
}  // namespace

TEST(ScobaAllocator, EqualsBruteForceDeterministic)
{
    randomAgainstBrute(Model::Deterministic, 101);
}

TEST(ScobaAllocator, EqualsBruteForceFailureReveal)
{
    randomAgainstBrute(Model::FailureReveal, 202);
}

TEST(ScobaAllocator, EqualsBruteForceDiscreteTravel)
{
    randomAgainstBrute(Model::DiscreteTravel, 303);
}

TEST(ScobaAllocator, EqualsBruteForceRobotSpecificSuccess)
{
    randomAgainstBrute(Model::RobotSpecific, 404);
}

TEST(ScobaAllocator, EqualsExactOracleInDeterministicLimit)
{
    std::mt19937_64 rng(505);
    for (int k = 0; k < 1000; ++k)
    {
        const int robots = std::uniform_int_distribution<int>(1, 3)(rng);
        const int tasks = std::uniform_int_distribution<int>(1, k < 950 ? 7 : 11)(rng);
        const AllocationProblem problem =
            test::toProblem(test::randomInstance(rng, robots, tasks, Model::Deterministic));
        ASSERT_TRUE(problem.deterministicLimit());
        ExactAllocator exact;
        const auto e = exact.allocate(problem);
        ASSERT_TRUE(e.certified);
        ASSERT_NEAR(scobaValue(problem), e.expectedUtility, 1e-9) << "instance " << k;
    }
}

TEST(ScobaAllocator, PolicyTreeIsConsistentWithItsValue)
{
    std::mt19937_64 rng(606);
    for (int k = 0; k < 200; ++k)
    {
        const auto in = test::randomInstance(rng, 2, 6, Model::DiscreteTravel);
        const AllocationProblem problem = test::toProblem(in);
        ScobaAllocator allocator;
        allocator.setPolicyTrees(true);
        const auto r = allocator.allocate(problem);
        ASSERT_EQ(r.policyTrees.size(), 2u);
        for (std::size_t i = 0; i < 2; ++i)
        {
            const PolicyTree &tree = r.policyTrees[i];
            ASSERT_FALSE(tree.truncated);
            EXPECT_NEAR(treeValue(tree, tree.nodes.empty() ? -1 : 0, problem), r.assignments[i].expectedUtility, 1e-9);
            for (const auto &node : tree.nodes)
            {
                double total = 0.0;
                for (const auto &b : node.branches)
                {
                    total += b.probability;
                    if (b.onTime)
                    {  // every start inside its window
                        const Task &t = problem.task(static_cast<std::size_t>(problem.taskIndex(node.task)));
                        EXPECT_GE(b.start, t.release);
                        EXPECT_LE(b.start + t.duration, t.deadline);
                        EXPECT_GE(b.start, b.arrival);
                    }
                }
                if (node.task >= 0)
                {
                    EXPECT_NEAR(total, 1.0, 1e-12);
                }
            }
        }
    }
}

TEST(ScobaAllocator, MonteCarloMeanMatchesPolicyValue)
{
    std::mt19937_64 rng(707);
    const auto in = test::randomInstance(rng, 1, 7, Model::DiscreteTravel);
    const AllocationProblem problem = test::toProblem(in);
    ScobaAllocator allocator;
    allocator.setPolicyTrees(true);
    const auto r = allocator.allocate(problem);
    const PolicyTree &tree = r.policyTrees[0];
    // Simulate the policy: at each node draw the travel outcome and the success from the problem's model
    // (not from the branch probabilities), then follow the matching branch.
    std::mt19937_64 sim(1234);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const int runs = 100000;
    double sum = 0.0, sumSq = 0.0;
    const auto &outcomes = problem.model().outcomes();
    for (int run = 0; run < runs; ++run)
    {
        double gain = 0.0;
        int node = tree.nodes.empty() ? -1 : 0;
        while (node >= 0 && tree.nodes[static_cast<std::size_t>(node)].task >= 0)
        {
            const PolicyNode &n = tree.nodes[static_cast<std::size_t>(node)];
            const std::size_t j = static_cast<std::size_t>(problem.taskIndex(n.task));
            double x = u01(sim);
            std::size_t k = 0;
            while (k + 1 < outcomes.size() && x >= outcomes[k].probability)
                x -= outcomes[k++].probability;
            const bool success = u01(sim) < problem.success(0, j);
            // branches appear per outcome in model order: success then failure if on time, else one late branch
            std::size_t b = 0;
            for (std::size_t kk = 0; kk < k; ++kk)
            {
                const auto &br = n.branches[b];
                b += br.onTime ? (problem.success(0, j) > 0.0) + (problem.success(0, j) < 1.0) : 1;
            }
            const PolicyBranch *chosen = &n.branches[b];
            if (chosen->onTime && problem.success(0, j) > 0.0 && problem.success(0, j) < 1.0 && !success)
                chosen = &n.branches[b + 1];
            if (chosen->onTime && chosen->success)
                gain += problem.task(j).utility;
            node = chosen->next;
        }
        sum += gain;
        sumSq += gain * gain;
    }
    const double mean = sum / runs;
    const double sigma = std::sqrt(std::max(0.0, sumSq / runs - mean * mean) / runs);
    EXPECT_NEAR(mean, r.expectedUtility, 4.0 * sigma + 1e-12);
    EXPECT_GT(r.expectedUtility, 0.0);
}

// docs/scoba.md §6, defects 1-4 mapped to the warehouse model (all tasks at one place, robot free at 0).
TEST(ScobaAllocator, Defect1ChainsAfterAnEarlyOutcome)
{
    // A = (START 1, FINISH 6, SUCCESS 7), p .6; B = (8, 13, 14), p .9: A then B is worth 1.5, not 0.9.
    auto p = colocated(1, {task(1, 1, 7, 6, 1.0, 0.6), task(2, 8, 14, 6, 1.0, 0.9)});
    p.setFailureDuration(0, 5);
    p.setFailureDuration(1, 5);
    EXPECT_NEAR(scobaValue(p), 1.5, 1e-12);
}

TEST(ScobaAllocator, Defect2BacksUpTheTaskReward)
{
    EXPECT_NEAR(scobaValue(colocated(1, {task(1, 1, 7, 6, 1000.0), task(2, 2, 11, 4, 1000.0)})), 2000.0, 1e-9);
}

TEST(ScobaAllocator, Defect3NoEventOverwritesAnother)
{
    EXPECT_NEAR(scobaValue(colocated(1, {task(1, 20, 35, 15), task(2, 10, 45, 10)})), 2.0, 1e-12);
}

TEST(ScobaAllocator, Defect4StartsLaterDueEarlier)
{
    EXPECT_NEAR(scobaValue(colocated(1, {task(1, 0, 20, 15), task(2, 1, 5, 4)})), 2.0, 1e-12);
}

TEST(ScobaAllocator, Defect5ConflictAnywhereOnThePolicy)
{
    // R1 can do A then B (2); R2 only B (1). The independent plans claim B twice; the answer is 2, not 3.
    auto p = colocated(2, {task(1, 0, 2, 2), task(2, 1, 6, 4)});
    p.setSuccess(1, 0, 0.0);
    EXPECT_NEAR(scobaValue(p), 2.0, 1e-12);
}

TEST(ScobaAllocator, Defect6ReplannedRobotLosesOnlyTheDisputedTask)
{
    // One task per robot (each takes the whole horizon). R1: A 1.0; R2: A .9, C .8; R3: C .7, D .6 -> 2.4.
    auto p = colocated(3, {task(1, 0, 10, 10), task(3, 0, 10, 10), task(4, 0, 10, 10)});
    const double pr[3][3] = {{1.0, 0.0, 0.0}, {0.9, 0.8, 0.0}, {0.0, 0.7, 0.6}};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            p.setSuccess(i, j, pr[i][j]);
    ScobaAllocator a;
    const auto r = a.allocate(p);
    EXPECT_NEAR(r.expectedUtility, 2.4, 1e-12);
    ASSERT_EQ(r.assignments.size(), 3u);
    EXPECT_EQ(r.assignments[0].plan.at(0).task, 1);
    EXPECT_EQ(r.assignments[1].plan.at(0).task, 3);
    EXPECT_EQ(r.assignments[2].plan.at(0).task, 4);
}

TEST(ScobaAllocator, Defect7ExhaustedBudgetIsConflictFreeAndFlagged)
{
    auto p = colocated(2, {task(1, 0, 10, 10)});
    p.setSuccess(0, 0, 0.9);
    p.setSuccess(1, 0, 0.8);
    ScobaAllocator a;
    a.setNodeBudget(0);
    a.setPolicyTrees(true);
    fleet::applyParam(a.params(), "lagrangian_bound", "0", "test", "scoba");  // it would certify 0.9 at once
    const auto r = a.allocate(p);
    EXPECT_TRUE(r.budgetExhausted);
    EXPECT_FALSE(r.certified);
    EXPECT_FALSE(r.note.empty());
    EXPECT_NEAR(r.expectedUtility, 0.9, 1e-12);
    EXPECT_NEAR(r.gapBound, 0.8, 1e-12);  // the popped root claimed 1.7
    expectConflictFree(p, r);
    EXPECT_TRUE(r.assignments[1].plan.empty());
    ScobaAllocator unlimited;
    const auto u = unlimited.allocate(p);
    EXPECT_TRUE(u.certified);
    EXPECT_NEAR(u.expectedUtility, 0.9, 1e-12);
}

TEST(ScobaAllocator, ExhaustedBudgetOnRandomInstancesStaysConflictFree)
{
    std::mt19937_64 rng(808);
    for (int k = 0; k < 150; ++k)
    {
        const auto in = test::randomInstance(rng, 3, 5, Model::DiscreteTravel);
        const AllocationProblem problem = test::toProblem(in);
        ScobaAllocator a;
        a.setNodeBudget(k % 3);
        a.setPolicyTrees(true);
        const auto r = a.allocate(problem);
        expectConflictFree(problem, r);
        const double optimum = test::brutePartitionValue(in);
        EXPECT_LE(r.expectedUtility, optimum + 1e-9);
        if (r.budgetExhausted)
        {
            EXPECT_FALSE(r.certified);
        }
        if (r.certified)  // by the search or by the Lagrangian bound
        {
            EXPECT_NEAR(r.expectedUtility, optimum, 1e-9);
        }
    }
}

TEST(ScobaAllocator, ACallBudgetStopsTheSearchLikeItsOwnTimeBudget)
{
    // A caller's wall-clock bound (setCallBudget, the policy's allocation_budget) and the `time_budget` parameter
    // bound a call alike, the smaller of the two applying. Spent before the search starts, either leaves a
    // conflict-free allocation no worse than its warm start (CBBA's first round), flagged unless the search had
    // nothing to resolve.
    std::mt19937_64 rng(4242);
    int callCuts = 0, paramCuts = 0;
    for (int k = 0; k < 30; ++k)
    {
        const auto in = test::randomInstance(rng, 3, 6, Model::DiscreteTravel);
        const AllocationProblem problem = test::toProblem(in);
        const double optimum = test::brutePartitionValue(in);
        CbbaAllocator oneRound;  // the warm start within a spent budget: CBBA's first round
        oneRound.setCallBudget(1e-9);
        const double cbba = oneRound.allocate(problem).expectedUtility;
        ScobaAllocator byCall;
        ASSERT_TRUE(byCall.setCallBudget(1e-9));
        ScobaAllocator byParam;
        fleet::applyParam(byParam.params(), "time_budget", "0.000000001", "test", "scoba");
        byParam.setCallBudget(3600.0);  // the smaller bound applies
        for (ScobaAllocator *a : {&byCall, &byParam})
        {
            const auto r = a->allocate(problem);
            expectConflictFree(problem, r);
            EXPECT_LE(r.expectedUtility, optimum + 1e-9) << k;
            EXPECT_GE(r.expectedUtility, cbba - 1e-9) << k;
            EXPECT_TRUE(r.budgetExhausted || r.certified) << k << ": " << r.note;
            EXPECT_TRUE(r.clockStopped) << k;  // the bound's steps at least
            if (r.budgetExhausted)
            {
                EXPECT_FALSE(r.certified) << k;
                ++(a == &byCall ? callCuts : paramCuts);
            }
        }
        // No bound (0) is the default: the same answer as an allocator never given one.
        ScobaAllocator unbounded;
        unbounded.setCallBudget(0.0);
        const AllocationResult u = unbounded.allocate(problem);
        EXPECT_FALSE(u.clockStopped) << k;
        EXPECT_EQ(u.expectedUtility, ScobaAllocator().allocate(problem).expectedUtility) << k;
    }
    EXPECT_GT(callCuts, 10);
    EXPECT_GT(paramCuts, 10);
}

TEST(ScobaAllocator, Defect8OnTimeProbabilityUsesTheRemainingTime)
{
    // Travel 10 s nominal, +-25 % with equal odds; deadline 100. Leaving at 95: 0; leaving at 90: 0.5.
    for (double ready : {95.0, 90.0})
    {
        AllocationProblem p({{1, {0, 0}, ready}}, {task(1, 0, 100, 0)}, {{10.0}}, {{0.0}},
                            TravelModel::discrete({{0.5, 0.75}, {0.5, 1.25}}));
        EXPECT_NEAR(scobaValue(p), ready == 95.0 ? 0.0 : 0.5, 1e-12);
    }
}

TEST(ScobaAllocator, Defect9ZeroGainAttemptsAreNotActions)
{
    ScobaAllocator a;
    a.setPolicyTrees(true);
    const auto r = a.allocate(colocated(1, {task(1, 0, 10, 1, 1.0, 0.0), task(2, 0, 10, 1, 0.0, 1.0)}));
    EXPECT_EQ(r.expectedUtility, 0.0);
    EXPECT_TRUE(r.assignments[0].plan.empty());
    ASSERT_EQ(r.policyTrees.size(), 1u);
    ASSERT_EQ(r.policyTrees[0].nodes.size(), 1u);
    EXPECT_EQ(r.policyTrees[0].nodes[0].task, -1);  // stop
}

TEST(ScobaAllocator, Defect10ResolveHasTheNodeCountOfAFreshSolve)
{
    std::mt19937_64 rng(909);
    const AllocationProblem problem = test::toProblem(test::randomInstance(rng, 3, 7, Model::DiscreteTravel));
    ScobaAllocator a;
    const auto first = a.allocate(problem);
    for (int k = 0; k < 3; ++k)
    {
        const auto again = a.allocate(problem);
        EXPECT_EQ(again.lowLevelStates, first.lowLevelStates);
        EXPECT_EQ(again.nodesExpanded, first.nodesExpanded);
        EXPECT_EQ(again.expectedUtility, first.expectedUtility);
    }
}

TEST(ScobaAllocator, DeadlineOrderCounterexample)
{
    // Robot at x=0; A at x=1 in [0, 20]; B at x=10 in [0, 12]; Delta = 1: A then B gives 2 (deadline order gives 1).
    EXPECT_NEAR(scobaValue(onLine({0.0}, {1.0, 10.0}, {task(1, 0, 20, 1), task(2, 0, 12, 1)})), 2.0, 1e-12);
}

namespace
{
    /** docs/scoba.md §5: R1 sits at A, R2 at distance 1 from B only. */
    AllocationProblem section4(double utilityA, double now = 0.0, double r1Ready = 0.0, bool r1AtA = true,
                               bool includeA = true)
    {
        std::vector<Task> tasks;
        Task a = task(1, 0, 8, 8, utilityA, 0.5);
        Task b = task(2, 6, 7, 1, 1.0, 1.0);
        if (includeA)
            tasks.push_back(a);
        tasks.push_back(b);
        std::vector<RobotStart> robots{{1, {0, 0}, r1Ready}, {2, {0, 0}, 0.0}};
        std::vector<std::vector<double>> rt, tt;
        const double r1ToA = r1AtA ? 0.0 : 100.0;
        if (includeA)
        {
            rt = {{r1ToA, 1.0}, {100.0, 1.0}};
            tt = {{0.0, 1.0}, {1.0, 0.0}};
        }
        else
        {
            rt = {{1.0}, {1.0}};
            tt = {{0.0}};
        }
        AllocationProblem p(robots, tasks, rt, tt, TravelModel::deterministic(), now);
        const std::size_t bIndex = includeA ? 1 : 0;
        if (includeA)
            p.setFailureDuration(0, 5.0);
        p.setSuccess(0, bIndex, 1.0);
        p.setSuccess(1, bIndex, 0.5);
        if (includeA)
            p.setSuccess(1, 0, 0.5);
        return p;
    }

    /** Two-epoch closed loop: plan at 0, R1 attempts A; its outcome is known at 5 (failure frees it then, success
        keeps it busy until 8); replan at 5 with only B open. Exact over A's two outcomes. */
    double closedLoop(double utilityA)
    {
        ScobaAllocator a;
        const auto first = a.allocate(section4(utilityA));
        EXPECT_EQ(first.assignments[0].plan.at(0).task, 1);  // R1 starts A at once
        // A succeeded: R1 busy until 8 (B impossible for it), R2 free at its start.
        const double afterSuccess = a.allocate(section4(utilityA, 5.0, 8.0, true, false)).expectedUtility;
        // A failed: R1 free at A at 5.
        const double afterFailure = a.allocate(section4(utilityA, 5.0, 5.0, true, false)).expectedUtility;
        return 0.5 * (utilityA + afterSuccess) + 0.5 * afterFailure;
    }
}  // namespace

TEST(ScobaAllocator, Section4PartitionValueAndClosedLoop)
{
    EXPECT_NEAR(scobaValue(section4(1.0)), 1.0, 1e-12);
    EXPECT_NEAR(scobaValue(section4(1.2)), 1.1, 1e-12);
    EXPECT_NEAR(closedLoop(1.0), 1.25, 1e-12);
    EXPECT_NEAR(closedLoop(1.2), 1.35, 1e-12);
}

TEST(ScobaAllocator, RemovingATaskOrDelayingNeverRaisesARobotsValue)
{
    std::mt19937_64 rng(1001);
    for (int k = 0; k < 300; ++k)
    {
        auto in = test::randomInstance(rng, 1, 7, k % 2 ? Model::DiscreteTravel : Model::FailureReveal);
        const AllocationProblem problem = test::toProblem(in);
        scoba::PolicySearch search(problem);
        TaskSet all(problem.taskCount());
        for (std::size_t j = 0; j < problem.taskCount(); ++j)
            all.set(j);
        const double v = search.value(0, all);
        for (std::size_t j = 0; j < problem.taskCount(); ++j)
        {
            TaskSet without = all;
            without.reset(j);
            EXPECT_LE(search.value(0, without), v + 1e-12);
        }
        in.robots[0].ready += 3;
        const AllocationProblem later = test::toProblem(in);
        scoba::PolicySearch laterSearch(later);
        EXPECT_LE(laterSearch.value(0, all), v + 1e-12);
        EXPECT_EQ(search.boundViolations(), 0u);
        EXPECT_EQ(laterSearch.boundViolations(), 0u);
    }
}

TEST(ScobaAllocator, IndependentOfInputOrderAndDeterministic)
{
    std::mt19937_64 rng(1101);
    for (int k = 0; k < 100; ++k)
    {
        const auto in = test::randomInstance(rng, 3, 7, Model::DiscreteTravel);
        const AllocationProblem problem = test::toProblem(in);
        // The same instance with robots and tasks listed in reverse (same ids).
        std::vector<RobotStart> robots;
        std::vector<Task> tasks;
        for (std::size_t i = problem.robotCount(); i-- > 0;)
            robots.push_back(problem.robot(i));
        for (std::size_t j = problem.taskCount(); j-- > 0;)
            tasks.push_back(problem.task(j));
        std::vector<std::vector<double>> rt, tt;
        for (std::size_t i = problem.robotCount(); i-- > 0;)
        {
            rt.emplace_back();
            for (std::size_t j = problem.taskCount(); j-- > 0;)
                rt.back().push_back(problem.robotToTask(i, j));
        }
        for (std::size_t a = problem.taskCount(); a-- > 0;)
        {
            tt.emplace_back();
            for (std::size_t b = problem.taskCount(); b-- > 0;)
                tt.back().push_back(problem.taskToTask(a, b));
        }
        AllocationProblem reversed(robots, tasks, rt, tt, problem.model());
        for (std::size_t j = 0; j < problem.taskCount(); ++j)
            reversed.setFailureDuration(j, problem.failureDuration(j));
        ScobaAllocator a;
        const auto r1 = a.allocate(problem);
        const auto r2 = a.allocate(reversed);
        const auto r3 = a.allocate(problem);
        ASSERT_EQ(r1.expectedUtility, r2.expectedUtility);
        ASSERT_EQ(r1.expectedUtility, r3.expectedUtility);
        for (std::size_t i = 0; i < r1.assignments.size(); ++i)
        {
            ASSERT_EQ(r1.assignments[i].robot, r2.assignments[i].robot);
            ASSERT_EQ(r1.assignments[i].plan.size(), r2.assignments[i].plan.size());
            for (std::size_t s = 0; s < r1.assignments[i].plan.size(); ++s)
            {
                EXPECT_EQ(r1.assignments[i].plan[s].task, r2.assignments[i].plan[s].task);
                EXPECT_EQ(r1.assignments[i].plan[s].start, r2.assignments[i].plan[s].start);
                EXPECT_EQ(r1.assignments[i].plan[s].task, r3.assignments[i].plan[s].task);
            }
        }
    }
}

TEST(ScobaAllocator, StateCapStillGivesAConflictFreeFlaggedResult)
{
    std::mt19937_64 rng(1201);
    for (int k = 0; k < 50; ++k)
    {
        const auto in = test::randomInstance(rng, 3, 7, Model::DiscreteTravel);
        const AllocationProblem problem = test::toProblem(in);
        ScobaAllocator a;
        fleet::applyParam(a.params(), "state_cap", std::to_string(k % 10), "test", "scoba");
        const auto r = a.allocate(problem);
        std::vector<int> seen;
        for (const auto &as : r.assignments)
            for (const auto &e : as.plan)
            {
                EXPECT_EQ(std::count(seen.begin(), seen.end(), e.task), 0);
                seen.push_back(e.task);
            }
        EXPECT_LE(r.expectedUtility, test::brutePartitionValue(in) + 1e-9);
        if (!r.certified)
        {
            EXPECT_TRUE(r.budgetExhausted);
            EXPECT_FALSE(r.note.empty());
        }
    }
}

TEST(ScobaAllocator, BoundIsAdmissibleAtEverySolvedState)
{
    // The time-capacity bound against the exact values at every state the search solves exactly, for every
    // model, on the full task set, on subsets and from later starts.
    std::mt19937_64 rng(1301);
    const Model models[] = {Model::Deterministic, Model::FailureReveal, Model::DiscreteTravel, Model::RobotSpecific};
    for (int k = 0; k < 400; ++k)
    {
        auto in = test::randomInstance(rng, 2, 7, models[k % 4]);
        in.robots[1].ready += k % 5;
        const AllocationProblem problem = test::toProblem(in);
        scoba::PolicySearch search(problem);
        for (std::size_t i = 0; i < 2; ++i)
            for (unsigned mask = 0; mask < (1u << problem.taskCount()); mask += 1u + (k % 7))
            {
                TaskSet allowed(problem.taskCount());
                for (std::size_t j = 0; j < problem.taskCount(); ++j)
                    if (mask >> j & 1u)
                        allowed.set(j);
                search.value(i, allowed);
            }
        EXPECT_EQ(search.boundViolations(), 0u) << "instance " << k;
    }
}

TEST(ScobaAllocator, RestrictedSearchIsFlaggedConflictFreeAndNotBelowCbba)
{
    // A root state budget too small for the exact root policies: the search runs on CBBA-derived candidate sets.
    std::mt19937_64 rng(1401);
    int restricted = 0;
    for (int k = 0; k < 100; ++k)
    {
        const auto in = test::randomInstance(rng, 3, 6, k % 2 ? Model::DiscreteTravel : Model::Deterministic);
        const AllocationProblem problem = test::toProblem(in);
        ScobaAllocator a;
        fleet::applyParam(a.params(), "root_state_budget", std::to_string(k % 4), "test", "scoba");
        a.setPolicyTrees(true);
        const auto r = a.allocate(problem);
        CbbaAllocator cbba;
        EXPECT_GE(r.expectedUtility, cbba.allocate(problem).expectedUtility - 1e-12);
        EXPECT_LE(r.expectedUtility, test::brutePartitionValue(in) + 1e-9);
        expectConflictFree(problem, r);
        double sum = 0.0;
        for (std::size_t i = 0; i < r.assignments.size(); ++i)
        {
            sum += r.assignments[i].expectedUtility;
            if (!r.policyTrees.empty())
            {
                const PolicyTree &tree = r.policyTrees[i];
                EXPECT_NEAR(treeValue(tree, tree.nodes.empty() ? -1 : 0, problem), r.assignments[i].expectedUtility,
                            1e-9);
            }
        }
        EXPECT_NEAR(sum, r.expectedUtility, 1e-9);
        if (r.note.find("restricted") != std::string::npos)
        {
            ++restricted;
            if (r.certified)  // only through the Lagrangian bound, which it then meets: the optimum
            {
                EXPECT_GE(r.expectedUtility, r.upperBound - 1e-9 * (1.0 + r.upperBound));
                EXPECT_NEAR(r.expectedUtility, test::brutePartitionValue(in), 1e-9);
            }
        }
    }
    EXPECT_GT(restricted, 30);
}

TEST(ScobaAllocator, EqualsTheExactOracleOnTheMixedFamily)
{
    // Loose, tight, chained and nested windows, zero durations, shared cells, late robots, p in {0, 1}: where the
    // oracle runs (deterministic travel) SCoBA is certified and equal to it.
    int compared = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed)
    {
        const AllocationProblem problem = test::smallMixedInstance(seed, 5, 5);
        const AllocationResult exact = ExactAllocator().allocate(problem);
        ASSERT_TRUE(exact.certified);
        const AllocationResult r = ScobaAllocator().allocate(problem);
        expectConflictFree(problem, r);
        if (!r.certified)
            continue;  // a budget ran out: covered by the warm-start test below
        EXPECT_NEAR(r.expectedUtility, exact.expectedUtility, 1e-9) << "seed " << seed;
        ++compared;
    }
    EXPECT_GE(compared, 30);
}

TEST(ScobaAllocator, ACappedSearchIsWorthAtLeastItsCbbaWarmStart)
{
    // Budgets from none to small, both models, both instance families: the answer is never below CBBA's plan,
    // conflict-free, and never claims optimality it did not prove.
    for (std::uint64_t seed = 1; seed <= 24; ++seed)
    {
        MixedOptions o;
        o.robots = 2 + static_cast<int>(seed % 4);
        o.tasks = 8 + static_cast<int>(seed % 3) * 6;
        o.seed = seed;
        const TravelModel model =
            seed % 2 ? TravelModel::discrete({{0.25, 0.75}, {0.5, 1.0}, {0.25, 1.5}}) : TravelModel::deterministic();
        const AllocationProblem problem = generateMixedInstance(o, model);
        const double cbba = CbbaAllocator().allocate(problem).expectedUtility;
        for (const char *budget : {"state_cap", "root_state_budget", "restricted_state_budget", "node_budget"})
            for (const char *value : {"0", "1", "7", "60"})
            {
                ScobaAllocator a;
                fleet::applyParam(a.params(), budget, value, "test", "scoba");
                if (std::string(budget) == "root_state_budget")
                    fleet::applyParam(a.params(), "restricted_state_budget", value, "test", "scoba");
                const AllocationResult r = a.allocate(problem);
                EXPECT_GE(r.expectedUtility, cbba) << "seed " << seed << " " << budget << "=" << value;
                expectConflictFree(problem, r);
                if (r.certified)
                {
                    EXPECT_FALSE(r.budgetExhausted);
                }
            }
    }
}
