#include "allocation/LagrangianBound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "allocation/TaskSet.h"
#include "allocation/scoba/PolicySearch.h"

namespace fleet
{
    namespace allocation
    {
        PricedBound::PricedBound(const AllocationProblem &problem, std::vector<double> prices,
                                 const LagrangianOptions &options)
            : problem_(problem)
            , prices_(std::move(prices))
            , options_(options)
            , failedAt_(problem.robotCount(), std::numeric_limits<std::size_t>::max())
        {
            const std::size_t m = problem.taskCount();
            for (double lambda : prices_)
                constant_ += lambda;
            // Robot i's priced utilities: p_ij u'_ij = p_ij u_j - lambda_j, clamped from below (raising a utility
            // only raises the bound). With deterministic travel and the triangle inequality, skipping a task never
            // makes a later one later, so a net loss is clamped at 0 and left out. Otherwise a policy may attempt
            // a task at a loss on its way (two legs with independent travel times can be on time more often than
            // one): such tasks keep a tiny positive utility, so that they stay actions of the exact priced search.
            waypoints_ = !(problem.model().isDeterministic() && problem.metric());
            const std::size_t copies = problem.hasRobotSpecificSuccess() ? problem.robotCount() : 1;
            for (std::size_t c = 0; c < copies; ++c)
            {
                auto priced = std::make_unique<AllocationProblem>(problem);
                for (std::size_t j = 0; j < m; ++j)
                {
                    const double p = problem.success(c, j), u = problem.task(j).utility;
                    const double floor = waypoints_ ? kWaypointUtility * u : 0.0;
                    priced->setUtility(j, p > 0.0 ? std::max(floor, u - prices_[j] / p) : 0.0);
                }
                search_.push_back(std::make_unique<scoba::PolicySearch>(*priced));
                priced_.push_back(std::move(priced));
            }
        }

        PricedBound::~PricedBound() = default;

        double PricedBound::robot(std::size_t robot, const TaskSet &allowed, std::vector<double> *attempts, bool *exact)
        {
            scoba::PolicySearch &search = *search_[search_.size() == 1 ? 0 : robot];
            TaskSet gaining = allowed;
            allowed.forEach(
                [&](std::size_t j)
                {
                    if (!(problem_.success(robot, j) * problem_.task(j).utility > prices_[j]))
                        gaining.reset(j);
                });
            // the exact search's tasks: the gaining ones, or every allowed one when a loss may pay on the way
            const TaskSet &actions = waypoints_ ? allowed : gaining;
            const std::size_t count = actions.count();
            if (exact)
                *exact = false;
            if (count <= options_.exactTasks && count < failedAt_[robot])
            {
                search.setStateCap(search.statesSolved() + options_.exactStates);
                try
                {
                    const double value = search.value(robot, actions);
                    if (attempts)
                        *attempts = search.attemptProbabilities(robot, actions);
                    if (exact)
                        *exact = true;
                    return value;
                }
                catch (const scoba::StateCapReached &)
                {
                    failedAt_[robot] = count;
                }
            }
            // The capacity bound over the gaining tasks: tasks attempted at a loss only use up capacity.
            std::vector<double> fractions;
            const double value = search.rootBound(robot, gaining, fractions);
            if (attempts)
                *attempts = std::move(fractions);
            return value;
        }

        LagrangianResult lagrangianBound(const AllocationProblem &problem, double lowerBound,
                                         const LagrangianOptions &options)
        {
            const std::size_t n = problem.robotCount(), m = problem.taskCount();
            LagrangianResult out;
            out.bound = std::numeric_limits<double>::infinity();
            if (std::chrono::steady_clock::now() > options.deadline)
            {
                out.clockStopped = true;
                return out;  // no time even for L(cap): no bound
            }
            // cap_j = max_i p_ij u_j over the robots that can be on time for j: the most one attempt earns. At
            // lambda = cap no robot gains from any task, so L(cap) = sum_j cap_j (every task served, once).
            std::vector<double> cap(m, 0.0), prices(m, 0.0), share(m), attempts;
            std::vector<TaskSet> feasible;
            {
                // Start at cap_j (1 - 1/k_j) for a task k_j robots can reach: the price at which k_j robots that
                // each attempt it with certainty stop gaining from it together (0 for a task only one can reach).
                scoba::PolicySearch reach(problem);
                std::vector<int> reachers(m, 0);
                for (std::size_t i = 0; i < n; ++i)
                {
                    feasible.push_back(reach.feasibleFromStart(i));
                    feasible.back().forEach(
                        [&](std::size_t j)
                        {
                            ++reachers[j];
                            cap[j] = std::max(cap[j], problem.success(i, j) * problem.task(j).utility);
                        });
                }
                for (std::size_t j = 0; j < m; ++j)
                    if (reachers[j] > 1)
                        prices[j] = cap[j] * (1.0 - 1.0 / reachers[j]);
            }
            out.prices = cap;
            out.bound = 0.0;
            for (std::size_t j = 0; j < m; ++j)
                out.bound += cap[j];
            double alpha = 1.0, best = std::numeric_limits<double>::infinity();
            int stale = 0;
            for (int step = 0; step < options.iterations; ++step)
            {
                if (std::chrono::steady_clock::now() > options.deadline)
                {
                    out.clockStopped = true;
                    break;
                }
                if (out.bound - lowerBound <= 1e-9 * (1.0 + std::abs(lowerBound)))
                    break;  // it meets a known allocation: no smaller bound exists
                PricedBound priced(problem, prices, options);
                double value = priced.constant();
                std::fill(share.begin(), share.end(), 0.0);
                out.exactRobots = 0;
                bool late = false;
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (std::chrono::steady_clock::now() > options.deadline)
                    {
                        late = true;
                        out.clockStopped = true;
                        break;
                    }
                    bool exact = false;
                    value += priced.robot(i, feasible[i], &attempts, &exact);
                    out.exactRobots += exact ? 1 : 0;
                    for (std::size_t j = 0; j < m; ++j)
                        share[j] += attempts[j];
                }
                if (late)
                    break;  // a step cut short is no bound
                ++out.iterations;
                if (value < out.bound)
                {
                    out.bound = value;
                    out.prices = prices;
                }
                if (value < best)
                {
                    best = value;
                    stale = 0;
                }
                else if (++stale >= 3)
                {
                    alpha /= 2.0;
                    stale = 0;
                }
                // dL/dlambda_j = 1 - sum_i P(i attempts j on time); projected onto [0, cap_j]. Polyak step towards
                // the known allocation.
                double norm = 0.0;
                std::vector<double> direction(m);
                for (std::size_t j = 0; j < m; ++j)
                {
                    direction[j] = 1.0 - share[j];
                    if ((prices[j] <= 0.0 && direction[j] > 0.0) || (prices[j] >= cap[j] && direction[j] < 0.0))
                        direction[j] = 0.0;
                    norm += direction[j] * direction[j];
                }
                const double length = norm > 0.0 ? alpha * std::max(0.0, value - lowerBound) / norm : 0.0;
                if (!(length > 0.0))
                    break;
                for (std::size_t j = 0; j < m; ++j)
                    prices[j] = std::min(cap[j], std::max(0.0, prices[j] - length * direction[j]));
            }
            return out;
        }

        void attachGapBound(const AllocationProblem &problem, AllocationResult &result,
                            const LagrangianOptions &options)
        {
            attachGapBound(result, lagrangianBound(problem, result.expectedUtility, options).bound);
        }

        void attachGapBound(AllocationResult &result, double upperBound)
        {
            result.upperBound = std::min(result.upperBound, upperBound);
            if (result.certified)
            {
                result.gapBound = 0.0;
                return;
            }
            const double lagrangian = std::max(0.0, result.upperBound - result.expectedUtility);
            result.gapBound = result.gapBound > 0.0 ? std::min(result.gapBound, lagrangian) : lagrangian;
        }
    }  // namespace allocation
}  // namespace fleet
