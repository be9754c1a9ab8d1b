// The Lagrangian upper bound against independent optima: brute-force enumeration of the partition objective on
// tiny instances (every model), the subset-DP oracle on the mixed family, and the analytic case of tasks that no
// two robots can serve, where the relaxation is tight at zero prices.
#include <gtest/gtest.h>

#include <random>

#include "allocation/CbbaAllocator.h"
#include "allocation/ExactAllocator.h"
#include "allocation/InstanceGenerator.h"
#include "allocation/LagrangianBound.h"
#include "allocation/RouteEvaluation.h"
#include "allocation/scoba/PolicySearch.h"
#include "tests/allocation/TestInstances.h"

using namespace fleet;
using namespace fleet::allocation;
using test::Model;

TEST(LagrangianBound, IsAtLeastTheBruteForceOptimumInEveryModel)
{
    // With uncertain travel a task attempted at a loss can make a later one more likely on time (two legs with
    // independent times): the streams below hold such instances, which a bound that left those tasks out misses.
    const std::vector<std::pair<Model, std::uint64_t>> streams{{Model::Deterministic, 101},
                                                               {Model::FailureReveal, 202},
                                                               {Model::DiscreteTravel, 303},
                                                               {Model::RobotSpecific, 404}};
    for (const auto &stream : streams)
    {
        std::mt19937_64 rng(stream.second);
        for (int k = 0; k < 1000; ++k)
        {
            const int robots = std::uniform_int_distribution<int>(1, 3)(rng);
            const int tasks = std::uniform_int_distribution<int>(1, robots == 3 ? 6 : 7)(rng);
            const auto in = test::randomInstance(rng, robots, tasks, stream.first);
            const AllocationProblem problem = test::toProblem(in);
            const double optimum = test::brutePartitionValue(in);
            CbbaAllocator cbba;
            // towards the optimum itself, towards an allocation's value (the subgradient steps run) and towards
            // 0 (large steps)
            for (double lower : {optimum, cbba.allocate(problem).expectedUtility, 0.0})
            {
                const LagrangianResult r = lagrangianBound(problem, lower);
                ASSERT_GE(r.bound, optimum - 1e-9) << "instance " << k << " seed " << stream.second;
                // a step runs unless L(cap), every reachable task served once by its best robot, meets it
                EXPECT_TRUE(r.iterations >= 1 || r.bound <= lower + 1e-9 * (1.0 + lower));
                for (std::size_t j = 0; j < problem.taskCount(); ++j)
                {
                    EXPECT_GE(r.prices[j], 0.0);
                    EXPECT_LE(r.prices[j], problem.task(j).utility);
                }
            }
        }
    }
}

TEST(LagrangianBound, IsAtLeastTheExactOptimumOnTheMixedFamily)
{
    for (std::uint64_t seed = 1; seed <= 20; ++seed)
    {
        const AllocationProblem problem = test::smallMixedInstance(seed, 6, 4);
        ExactAllocator exact;
        const AllocationResult best = exact.allocate(problem);
        ASSERT_TRUE(best.certified);
        EXPECT_GE(lagrangianBound(problem, best.expectedUtility).bound, best.expectedUtility - 1e-9) << seed;
    }
}

TEST(LagrangianBound, IsTheOptimumWhenNoTwoRobotsCanServeATask)
{
    // Robots 100 cells apart; every task is 1-3 cells from one robot and due before any other robot arrives.
    std::mt19937_64 rng(1502);
    for (Model model : {Model::Deterministic, Model::DiscreteTravel})
        for (int k = 0; k < 8; ++k)
        {
            test::TinyInstance in = test::randomInstance(rng, 3, 6, model);
            for (std::size_t i = 0; i < in.robots.size(); ++i)
                in.robots[i] = {100 * static_cast<int>(i), 0, 0.0};
            for (std::size_t j = 0; j < in.tasks.size(); ++j)
            {
                test::TinyTask &t = in.tasks[j];
                t.x = 100 * static_cast<int>(j % 3) + 1 + static_cast<int>(j / 3);
                t.y = static_cast<int>(j % 2);
                t.release = 0.0;
                t.deadline = std::min(t.deadline, 40.0);
                t.duration = std::min(t.duration, 3.0);
                t.failDuration = std::min(t.failDuration, t.duration);
                t.deadline = std::max(t.deadline, t.duration);
            }
            const AllocationProblem problem = test::toProblem(in);
            const double optimum = test::brutePartitionValue(in);
            const LagrangianResult r = lagrangianBound(problem, 0.0, LagrangianOptions{1});
            EXPECT_EQ(r.exactRobots, problem.robotCount());
            EXPECT_NEAR(r.bound, optimum, 1e-9) << "instance " << k;
        }
}

TEST(LagrangianBound, GapBoundOfAResultCoversItsDistanceToTheOptimum)
{
    std::mt19937_64 rng(1503);
    for (int k = 0; k < 40; ++k)
    {
        const auto in = test::randomInstance(rng, 2, 5, Model::Deterministic);
        const AllocationProblem problem = test::toProblem(in);
        const double optimum = test::brutePartitionValue(in);
        AllocationResult nothing = routeResult("none", problem, std::vector<std::vector<int>>(problem.robotCount()));
        attachGapBound(problem, nothing);
        EXPECT_GE(nothing.gapBound, optimum - 1e-9);
        EXPECT_GE(nothing.upperBound, optimum - 1e-9);
    }
}

TEST(LagrangianBound, IsAtMostEveryTaskServedOnceByItsBestRobot)
{
    // L(cap) = sum_j max_i p_ij u_j (over the robots that can be on time) is one of the bounds it takes the
    // smallest of; the sum over every task and robot, from the test instance itself, is above it.
    std::mt19937_64 rng(1504);
    for (Model model : {Model::Deterministic, Model::FailureReveal, Model::DiscreteTravel, Model::RobotSpecific})
        for (int k = 0; k < 30; ++k)
        {
            const auto in = test::randomInstance(rng, std::uniform_int_distribution<int>(1, 3)(rng),
                                                 std::uniform_int_distribution<int>(1, 6)(rng), model);
            double everyTask = 0.0;
            for (std::size_t j = 0; j < in.tasks.size(); ++j)
            {
                double best = 0.0;
                for (std::size_t i = 0; i < in.robots.size(); ++i)
                    best = std::max(best, in.p[i][j] * in.tasks[j].utility);
                everyTask += best;
            }
            const AllocationProblem problem = test::toProblem(in);
            EXPECT_LE(lagrangianBound(problem, 0.0).bound, everyTask + 1e-9) << "instance " << k;
        }
}

TEST(LagrangianBound, PolicyAttemptProbabilitiesReproduceItsValue)
{
    // E[U] of a robot's policy = sum_j p_ij u_j P(j attempted on time): the forward pass of the probabilities
    // against the backward expectimax values.
    std::mt19937_64 rng(1505);
    for (Model model : {Model::Deterministic, Model::FailureReveal, Model::DiscreteTravel, Model::RobotSpecific})
        for (int k = 0; k < 30; ++k)
        {
            const auto in = test::randomInstance(rng, 2, std::uniform_int_distribution<int>(1, 7)(rng), model);
            const AllocationProblem problem = test::toProblem(in);
            scoba::PolicySearch search(problem);
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
            {
                const TaskSet all = search.feasibleFromStart(i);
                const std::vector<double> attempts = search.attemptProbabilities(i, all);
                double value = 0.0;
                for (std::size_t j = 0; j < problem.taskCount(); ++j)
                {
                    EXPECT_GE(attempts[j], 0.0);
                    EXPECT_LE(attempts[j], 1.0 + 1e-12);
                    value += problem.success(i, j) * problem.task(j).utility * attempts[j];
                }
                EXPECT_NEAR(value, search.value(i, all), 1e-9 * (1.0 + value)) << "instance " << k;
            }
        }
}
