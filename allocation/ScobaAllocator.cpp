#include "allocation/ScobaAllocator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_set>

#include "allocation/AllocatorRegistry.h"
#include "allocation/CbbaAllocator.h"
#include "allocation/LagrangianBound.h"
#include "allocation/RouteEvaluation.h"
#include "allocation/TaskSet.h"
#include "allocation/scoba/PolicySearch.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            /** A high-level node: each robot's allowed set, optimal value and USED set within it. */
            struct SearchNode
            {
                std::vector<TaskSet> allowed;
                std::vector<double> values;
                std::vector<TaskSet> used;
                double total{0.0};
                std::size_t conflicts{0};    ///< tasks on two or more USED sets (tie-break only)
                std::vector<double> priced;  ///< per robot, the Lagrangian bound of its priced problem over allowed
                double pricedTotal{std::numeric_limits<double>::infinity()};  ///< sum_j lambda_j + sum of priced
                std::size_t serial{0};
            };

            struct Conflict
            {
                std::size_t task;
                std::vector<std::size_t> robots;
            };

            /** The smallest task index on the USED sets of two or more robots, with those robots. */
            bool findConflict(const SearchNode &n, std::size_t taskCount, Conflict &out)
            {
                TaskSet seen(taskCount);
                std::size_t first = taskCount;
                for (const TaskSet &u : n.used)
                {
                    first = std::min(first, u.firstCommon(seen));
                    seen |= u;
                }
                if (first == taskCount)
                    return false;
                out.task = first;
                out.robots.clear();
                for (std::size_t i = 0; i < n.used.size(); ++i)
                    if (n.used[i].test(first))
                        out.robots.push_back(i);
                return true;
            }

            std::size_t countConflicts(const SearchNode &n, std::size_t taskCount)
            {
                TaskSet seen(taskCount), twice(taskCount);
                for (const TaskSet &u : n.used)
                {
                    TaskSet both = u;
                    both &= seen;
                    twice |= both;
                    seen |= u;
                }
                return twice.count();
            }

            /** Hash of a node's constraint set (the allowed sets): identical sets have identical subtrees. */
            struct AllowedHash
            {
                std::size_t operator()(const std::vector<TaskSet> &v) const
                {
                    std::size_t h = 0;
                    for (const TaskSet &s : v)
                        h = h * 1000003u ^ s.hash();
                    return h;
                }
            };

            /** Strong branching: among all conflicting tasks, the one whose best child has the lowest value (the
                largest certain drop of the bound; a cardinal conflict if below the parent). Ties: smallest id. The
                tasks are scored in id order until the search has solved \e stateLimit states. */
            void chooseStrongConflict(const SearchNode &n, std::size_t taskCount, scoba::PolicySearch &search,
                                      std::size_t stateLimit, Conflict &out)
            {
                std::vector<std::size_t> owners(taskCount, 0);
                for (const TaskSet &u : n.used)
                    u.forEach([&](std::size_t j) { ++owners[j]; });
                double bestChild = std::numeric_limits<double>::infinity();
                for (std::size_t j = 0; j < taskCount && search.statesSolved() < stateLimit; ++j)
                {
                    if (owners[j] < 2)
                        continue;
                    std::vector<std::size_t> robots;
                    double lossSum = 0.0, minLossKept = std::numeric_limits<double>::infinity();
                    std::vector<double> loss;
                    for (std::size_t i = 0; i < n.used.size(); ++i)
                        if (n.used[i].test(j))
                        {
                            TaskSet without = n.allowed[i];
                            without.reset(j);
                            robots.push_back(i);
                            loss.push_back(n.values[i] - search.value(i, without));
                            lossSum += loss.back();
                        }
                    for (double l : loss)  // child k keeps j: everybody else in K loses it
                        minLossKept = std::min(minLossKept, lossSum - l);
                    const double child = n.total - minLossKept;
                    if (child < bestChild)
                    {
                        bestChild = child;
                        out.task = j;
                        out.robots = robots;
                    }
                }
            }

            void replan(SearchNode &n, std::size_t i, scoba::PolicySearch &search)
            {
                n.total -= n.values[i];
                n.values[i] = search.value(i, n.allowed[i]);
                n.used[i] = search.used(i, n.allowed[i]);
                n.total += n.values[i];
            }

            double sum(const std::vector<double> &v)
            {
                double s = 0.0;
                for (double x : v)
                    s += x;
                return s;
            }

            /** Budget exhausted: resolve the remaining conflicts greedily, deterministically. */
            void repair(SearchNode &n, std::size_t taskCount, scoba::PolicySearch &search)
            {
                Conflict c;
                while (findConflict(n, taskCount, c))
                {
                    std::size_t keeper = c.robots.front();
                    double worstLoss = -1.0;
                    for (std::size_t k : c.robots)
                    {
                        TaskSet without = n.allowed[k];
                        without.reset(c.task);
                        const double loss = n.values[k] - search.value(k, without);
                        if (loss > worstLoss)
                        {
                            worstLoss = loss;
                            keeper = k;
                        }
                    }
                    for (std::size_t k : c.robots)
                        if (k != keeper)
                        {
                            n.allowed[k].reset(c.task);
                            replan(n, k, search);
                        }
                }
                n.total = sum(n.values);
            }

            /** A conflict-free start for the incumbent: repeatedly fix the robot with the highest optimal value on
                the remaining pool and remove the tasks its policy uses (ties: smaller id). */
            SearchNode priorityGreedy(const SearchNode &root, std::size_t taskCount, scoba::PolicySearch &search)
            {
                SearchNode n = root;
                const std::size_t robots = root.allowed.size();
                TaskSet taken(taskCount);
                std::vector<bool> fixed(robots, false);
                for (std::size_t step = 0; step < robots; ++step)
                {
                    std::size_t pick = robots;
                    double pickValue = -1.0;
                    std::vector<TaskSet> allowed(robots);
                    for (std::size_t i = 0; i < robots; ++i)
                    {
                        if (fixed[i])
                            continue;
                        allowed[i] = root.allowed[i];
                        taken.forEach([&](std::size_t j) { allowed[i].reset(j); });
                        const double v = search.value(i, allowed[i]);
                        if (v > pickValue)
                        {
                            pickValue = v;
                            pick = i;
                        }
                    }
                    fixed[pick] = true;
                    n.allowed[pick] = allowed[pick];
                    n.values[pick] = pickValue;
                    n.used[pick] = search.used(pick, allowed[pick]);
                    taken |= n.used[pick];
                }
                n.total = sum(n.values);
                n.conflicts = 0;
                return n;
            }

            /** The routes (task indices in order) of a route-based result, one per robot index. */
            std::vector<std::vector<int>> routesOf(const AllocationProblem &problem, const AllocationResult &result)
            {
                std::vector<std::vector<int>> routes(problem.robotCount());
                for (const RobotAssignment &a : result.assignments)
                    for (const PlannedTask &t : a.plan)
                        routes[static_cast<std::size_t>(problem.robotIndex(a.robot))].push_back(
                            problem.taskIndex(t.task));
                return routes;
            }

            /** A node whose robots are each allowed exactly the tasks of their route: conflict-free. */
            SearchNode routeNode(const std::vector<std::vector<int>> &routes, std::size_t taskCount,
                                 scoba::PolicySearch &search)
            {
                SearchNode n;
                for (std::size_t i = 0; i < routes.size(); ++i)
                {
                    TaskSet own(taskCount);
                    for (int j : routes[i])
                        own.set(static_cast<std::size_t>(j));
                    n.allowed.push_back(own);
                    n.values.push_back(search.value(i, own));
                    n.used.push_back(search.used(i, own));
                }
                n.total = sum(n.values);
                return n;
            }

            /** True when the nominal schedule of \e route (nominal travel, every attempt succeeding) is on time. */
            bool nominallyOnTime(const AllocationProblem &problem, std::size_t robot, const std::vector<int> &route)
            {
                const auto plan = nominalSchedule(problem, robot, route);
                return std::all_of(plan.begin(), plan.end(), [](const PlannedTask &e) { return e.onTime; });
            }

            /** Candidate set of a robot for the restricted search: the tasks of its route and every task that can be
                inserted somewhere into that route keeping its nominal schedule on time (the insertion test of
                CBBA, Choi, Brunet, How 2009). */
            TaskSet insertable(const AllocationProblem &problem, std::size_t robot, const std::vector<int> &route,
                               const TaskSet &feasible)
            {
                TaskSet out(problem.taskCount());
                for (int j : route)
                    out.set(static_cast<std::size_t>(j));
                feasible.forEach(
                    [&](std::size_t j)
                    {
                        if (out.test(j))
                            return;
                        std::vector<int> longer = route;
                        longer.insert(longer.begin(), static_cast<int>(j));
                        for (std::size_t pos = 0; pos <= route.size(); ++pos)
                        {
                            if (pos > 0)
                                std::swap(longer[pos - 1], longer[pos]);
                            if (nominallyOnTime(problem, robot, longer))
                            {
                                out.set(j);
                                return;
                            }
                        }
                    });
                return out;
            }

            /** Root allowed sets: every task robot i can be on time for. If their exact solves need more than
                \e budget states, the candidate sets insertable() of \e routes instead: returns true (restricted). */
            bool solveRoot(SearchNode &root, const AllocationProblem &problem, scoba::PolicySearch &search,
                           const std::vector<std::vector<int>> &routes, std::size_t budget,
                           std::size_t restrictedBudget, std::size_t cap)
            {
                bool restricted = false;
                search.setStateCap(std::min(budget, cap));
                try
                {
                    for (std::size_t i = 0; i < problem.robotCount(); ++i)
                    {
                        root.allowed.push_back(search.feasibleFromStart(i));
                        root.values.push_back(search.value(i, root.allowed[i]));
                        root.used.push_back(search.used(i, root.allowed[i]));
                    }
                }
                catch (const scoba::StateCapReached &)
                {
                    restricted = true;
                }
                search.setStateCap(cap);
                if (restricted)
                {
                    // The restricted root and its first incumbent get \e restrictedBudget states more; beyond them
                    // the StateCapReached ends the search (the caller returns the CBBA warm start).
                    search.setStateCap(std::min(search.statesSolved() + restrictedBudget, cap));
                    root = SearchNode();
                    for (std::size_t i = 0; i < problem.robotCount(); ++i)
                    {
                        root.allowed.push_back(insertable(problem, i, routes[i], search.feasibleFromStart(i)));
                        root.values.push_back(search.value(i, root.allowed[i]));
                        root.used.push_back(search.used(i, root.allowed[i]));
                    }
                }
                root.total = sum(root.values);
                return restricted;
            }

            /** A route-based plan returned by SCoBA in place of its own, flagged. */
            AllocationResult fallback(AllocationResult plan, const std::string &note)
            {
                plan.solver = "scoba";
                plan.certified = false;
                plan.budgetExhausted = true;
                plan.gapBound = 0.0;
                plan.nodesExpanded = 0;
                plan.note = note;
                return plan;
            }

            /** The answer never worth less than the warm start: \e result, unless CBBA's plan (scored by the same
                expected-utility evaluation) is worth more, then that plan, flagged. Structural: every answer of
                ScobaAllocator::allocate() passes through here. */
            AllocationResult atLeastWarmStart(AllocationResult result, const AllocationResult &cbba)
            {
                // (a certified result is the optimum: CBBA can only tie it, up to rounding)
                if (result.certified || !(cbba.expectedUtility > result.expectedUtility))
                    return result;
                AllocationResult plan =
                    fallback(cbba, result.note.empty() ? "CBBA warm-start plan, worth more than the SCoBA policies "
                                                         "found within the budgets"
                                                       : result.note + "; CBBA warm-start plan, worth more");
                plan.nodesExpanded = result.nodesExpanded;
                plan.gapBound = result.gapBound;
                return plan;
            }

            struct ByValue
            {
                bool operator()(const SearchNode *a, const SearchNode *b) const
                {
                    // max-heap on value; equal values: fewer conflicts first, then creation order
                    if (a->total != b->total)
                        return a->total < b->total;
                    if (a->conflicts != b->conflicts)
                        return a->conflicts > b->conflicts;
                    return a->serial > b->serial;
                }
            };
        }  // namespace

        ScobaAllocator::ScobaAllocator()
        {
            auto count = [](std::size_t &member)
            {
                return std::make_pair([&member](int v) { member = static_cast<std::size_t>(v); },
                                      [&member] { return static_cast<int>(member); });
            };
            // high-level nodes expanded before the deterministic repair
            const auto nodes = count(nodeBudget_);
            declareParam<int>("node_budget", nodes.first, nodes.second, "0:1000:1000000000");
            // low-level states solved before the deterministic repair (checked between expansions)
            const auto states = count(stateBudget_);
            declareParam<int>("state_budget", states.first, states.second, "0:1000:1000000000");
            // hard limit on low-level states; reached before any conflict-free allocation: CBBA fallback
            const auto cap = count(stateCap_);
            declareParam<int>("state_cap", cap.first, cap.second, "0:1000:1000000000");
            // low-level states for the exact root policies; beyond it the search is restricted to candidate sets
            // from CBBA's routes (certified only by the Lagrangian bound)
            const auto root = count(rootStateBudget_);
            declareParam<int>("root_state_budget", root.first, root.second, "0:1000:1000000000");
            // low-level states for the restricted root policies and their first incumbent; beyond it: CBBA's plan
            const auto restrictedRoot = count(restrictedStateBudget_);
            declareParam<int>("restricted_state_budget", restrictedRoot.first, restrictedRoot.second,
                              "0:1000:1000000000");
            // seconds for the whole call, polled inside the policy search too (0 = none; not deterministic, use the
            // state and node budgets for reproducible runs)
            declareParam<double>(
                "time_budget", [this](double v) { setTimeBudget(v); }, [this] { return timeBudget_; }, "0.:0.1:1e6");
            // 1 = branch on the conflict with the largest bound drop; 0 = on the smallest task id
            declareParam<bool>(
                "strong_branching", [this](bool v) { strongBranching_ = v; }, [this] { return strongBranching_; },
                "0,1");
            // 1 = the Lagrangian upper bound certifies an incumbent that meets it, closes the conflict-search nodes
            // whose bound cannot beat the incumbent and bounds the gap; 0 = the conflict search alone
            declareParam<bool>(
                "lagrangian_bound", [this](bool v) { lagrangian_ = v; }, [this] { return lagrangian_; }, "0,1");
            // 1 = return each robot's policy tree
            declareParam<bool>(
                "policy_tree", [this](bool v) { setPolicyTrees(v); }, [this] { return policyTrees_; }, "0,1");
            // most decision nodes written per tree
            const auto tree = count(treeNodeCap_);
            declareParam<int>("tree_node_cap", tree.first, tree.second, "0:1000:1000000000");
        }

        AllocationResult ScobaAllocator::allocate(const AllocationProblem &problem)
        {
            const auto clockStart = std::chrono::steady_clock::now();
            budget_ = callLimit(timeBudget_);
            auto elapsed = [&]
            { return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count(); };
            // CBBA's plan: the warm start (a conflict-free incumbent from the start, the candidate sets of the
            // restricted search) and the floor of every answer.
            const auto deadline = clockStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                   std::chrono::duration<double>(budget_));
            CbbaAllocator cbbaAllocator;
            if (budget_ > 0.0)  // CBBA's rounds get half of it at most
                cbbaAllocator.setDeadline(clockStart + (deadline - clockStart) / 2);
            const AllocationResult cbba = cbbaAllocator.allocate(problem);
            // The Lagrangian upper bound towards CBBA's value: the gap of every answer, the pruning bound of the
            // conflict search, and a certificate for any incumbent that meets it. Within a time budget it gets up
            // to three quarters of it (CBBA half), so that its set-up and the search's end fit in the rest.
            LagrangianOptions lagrangian;
            if (budget_ > 0.0)
                lagrangian.deadline = clockStart + (deadline - clockStart) * 3 / 4;
            LagrangianResult bound;
            bound.bound = std::numeric_limits<double>::infinity();
            if (lagrangian_)
                bound = lagrangianBound(problem, cbba.expectedUtility, lagrangian);
            scoba::PolicySearch search(problem);  // one memo per planning epoch, fresh every call (defect 10)
            if (budget_ > 0.0)
                search.setDeadline(deadline);
            AllocationResult result;
            try
            {
                result = solveEpoch(problem, cbba, search, bound, lagrangian);
            }
            catch (const scoba::StateCapReached &)
            {
                // The exact per-robot policies are out of reach: CBBA's plan, said so.
                result = fallback(cbba, search.timedOut()
                                            ? "time budget (" + std::to_string(budget_) +
                                                  " s) ran out before a conflict-free SCoBA allocation was known: "
                                                  "CBBA warm-start plan"
                                            : "state_cap or root_state_budget reached before a conflict-free "
                                              "SCoBA allocation was known: CBBA warm-start plan");
            }
            result = atLeastWarmStart(std::move(result), cbba);
            if (lagrangian_ && std::isfinite(bound.bound))
            {
                if (!result.certified && result.expectedUtility >= bound.bound - 1e-9 * (1.0 + std::abs(bound.bound)))
                {
                    // whatever the budgets left (CBBA's plan included), it meets the bound of every allocation
                    result.certified = true;
                    result.budgetExhausted = false;  // a budget ended the search, not the answer's quality
                    result.note += (result.note.empty() ? "" : "; ") +
                                   std::string("the allocation meets the Lagrangian upper bound: optimal");
                }
                attachGapBound(result, bound.bound);
            }
            result.lowLevelStates = search.statesSolved();
            result.runtimeSeconds = elapsed();
            // Any part the clock cut: CBBA's rounds, the bound's steps, the policy search, or the conflict search.
            result.clockStopped = cbba.clockStopped || bound.clockStopped || search.timedOut() ||
                                  (budget_ > 0.0 && result.budgetExhausted && result.runtimeSeconds > budget_);
            return result;
        }

        AllocationResult ScobaAllocator::solveEpoch(const AllocationProblem &problem, const AllocationResult &cbba,
                                                    scoba::PolicySearch &search, const LagrangianResult &bound,
                                                    const LagrangianOptions &lagrangian)
        {
            const auto clockStart = std::chrono::steady_clock::now();
            auto elapsed = [&]
            { return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count(); };
            const std::size_t n = problem.robotCount();
            const std::size_t m = problem.taskCount();
            const std::vector<std::vector<int>> cbbaRoutes = routesOf(problem, cbba);

            std::vector<std::unique_ptr<SearchNode>> nodes;
            std::priority_queue<const SearchNode *, std::vector<const SearchNode *>, ByValue> open;
            auto root = std::make_unique<SearchNode>();
            const bool restricted =
                solveRoot(*root, problem, search, cbbaRoutes, rootStateBudget_, restrictedStateBudget_, stateCap_);
            root->conflicts = countConflicts(*root, m);
            // Lagrangian pruning: a node's priced bound (sum_j lambda_j plus each robot's priced optimum within its
            // allowed set) bounds every allocation of its subtree; a node whose bound cannot beat the incumbent is
            // closed. Its robots' priced values change only where the allowed sets do.
            std::unique_ptr<PricedBound> priced;
            if (lagrangian_ && !restricted && bound.prices.size() == m)
            {
                priced = std::make_unique<PricedBound>(problem, bound.prices, lagrangian);
                root->priced.resize(n);
                root->pricedTotal = priced->constant();
                for (std::size_t i = 0; i < n; ++i)
                {
                    root->priced[i] = priced->robot(i, root->allowed[i]);
                    root->pricedTotal += root->priced[i];
                }
            }
            std::unordered_set<std::vector<TaskSet>, AllowedHash> generated;
            generated.insert(root->allowed);
            open.push(root.get());
            nodes.push_back(std::move(root));

            AllocationResult result;
            result.solver = name();
            // Incumbent: the best conflict-free node known, from repairs of popped nodes (at expansion 0, 1, 2, 4,
            // ...) and from conflict-free children. Once no open node can beat it, it is optimal.
            // (In the restricted search CBBA's node is the better start, and the greedy would only spend states.)
            SearchNode incumbent =
                restricted ? routeNode(cbbaRoutes, m, search) : priorityGreedy(*nodes.front(), m, search);
            search.setStateCap(stateCap_);  // the restricted search's own budget ends with its first incumbent
            auto offer = [&](const SearchNode &candidate)
            {
                if (candidate.total > incumbent.total)
                    incumbent = candidate;
            };
            if (!restricted)
                offer(routeNode(cbbaRoutes, m, search));
            SearchNode final;
            std::size_t expanded = 0, pruned = 0;
            double poppedBound = incumbent.total;  // value of the node being expanded
            Conflict conflict;
            try
            {
                while (true)
                {
                    const double tolerance = 1e-9 * (1.0 + std::abs(incumbent.total));
                    if (incumbent.total >= bound.bound - tolerance)
                    {
                        final = incumbent;  // it meets the Lagrangian bound of every allocation
                        result.certified = true;
                        break;
                    }
                    if (open.empty() || open.top()->total <= incumbent.total + tolerance)
                    {
                        final = incumbent;  // no open node can do better
                        result.certified = !restricted;
                        break;
                    }
                    const SearchNode *best = open.top();
                    open.pop();
                    if (best->pricedTotal <= incumbent.total + tolerance)
                        continue;  // closed: its subtree cannot beat the incumbent
                    poppedBound = best->total;
                    if (!findConflict(*best, m, conflict))
                    {
                        final = *best;
                        result.certified = !restricted;
                        break;
                    }
                    const bool outOfTime = budget_ > 0.0 && elapsed() > budget_;
                    if (expanded >= nodeBudget_ || search.statesSolved() >= stateBudget_ || outOfTime)
                    {
                        if (!outOfTime)  // a last repair, unless the clock says stop now
                        {
                            SearchNode repaired = *best;
                            repair(repaired, m, search);
                            offer(repaired);
                        }
                        final = incumbent;
                        result.budgetExhausted = true;
                        result.gapBound = std::max(0.0, best->total - final.total);
                        result.note = "budget exhausted after " + std::to_string(expanded) + " high-level nodes and " +
                                      std::to_string(search.statesSolved()) +
                                      " low-level states: best conflict-free repair returned, not certified optimal";
                        break;
                    }
                    if ((expanded & (expanded - 1)) == 0)  // 0, 1, 2, 4, 8, ...
                    {
                        SearchNode repaired = *best;
                        repair(repaired, m, search);
                        offer(repaired);
                    }
                    ++expanded;
                    if (strongBranching_)
                        chooseStrongConflict(*best, m, search, stateBudget_, conflict);
                    for (std::size_t keeper : conflict.robots)  // ascending robot index = ascending id
                    {
                        auto child = std::make_unique<SearchNode>(*best);
                        child->serial = nodes.size();
                        for (std::size_t i : conflict.robots)
                            if (i != keeper)
                                child->allowed[i].reset(conflict.task);
                        if (!generated.insert(child->allowed).second)
                            continue;  // reached before through another branching order
                        for (std::size_t i : conflict.robots)
                            if (i != keeper)
                            {
                                replan(*child, i, search);
                                if (priced)
                                {
                                    child->pricedTotal -= child->priced[i];
                                    child->priced[i] = priced->robot(i, child->allowed[i]);
                                    child->pricedTotal += child->priced[i];
                                }
                            }
                        child->total = sum(child->values);
                        child->conflicts = countConflicts(*child, m);
                        if (child->conflicts == 0)
                            offer(*child);
                        if (std::min(child->total, child->pricedTotal) <=
                            incumbent.total + 1e-9 * (1.0 + std::abs(incumbent.total)))
                        {
                            ++pruned;
                            continue;  // closed at creation
                        }
                        open.push(child.get());
                        nodes.push_back(std::move(child));
                    }
                }
            }
            catch (const scoba::StateCapReached &)
            {
                final = incumbent;
                result.certified = false;
                result.budgetExhausted = true;
                const double bound = open.empty() ? poppedBound : std::max(poppedBound, open.top()->total);
                result.gapBound = std::max(0.0, bound - final.total);
                result.note = "state_cap reached after " + std::to_string(expanded) +
                              " high-level nodes: best conflict-free incumbent returned, not certified optimal";
            }

            if (restricted)
            {
                result.gapBound = 0.0;  // the restricted search's own bound covers its candidate sets only
                result.note = "exact root policies need more than root_state_budget (" +
                              std::to_string(rootStateBudget_) +
                              ") states: search restricted to the tasks insertable into each robot's CBBA route, " +
                              (result.certified ? "optimal: the allocation meets the Lagrangian upper bound"
                                                : "not certified, gap from the Lagrangian bound only") +
                              (result.note.empty() ? "" : "; " + result.note);
            }
            if (pruned > 0)
                result.note += (result.note.empty() ? "" : "; ") + std::to_string(pruned) +
                               " conflict-search nodes closed by the Lagrangian bound";
            for (std::size_t i = 0; i < n; ++i)
            {
                RobotAssignment a;
                a.robot = problem.robot(i).id;
                a.plan = nominalSchedule(problem, i, search.nominalRoute(i, final.allowed[i]));
                a.expectedUtility = final.values[i];
                result.assignments.push_back(std::move(a));
                if (policyTrees_)
                    result.policyTrees.push_back(search.tree(i, final.allowed[i], treeNodeCap_));
            }
            result.expectedUtility = final.total;
            result.nodesExpanded = expanded;
            result.lowLevelStates = search.statesSolved();
            result.runtimeSeconds = elapsed();
            return result;
        }
    }  // namespace allocation
}  // namespace fleet

FLEET_REGISTER_ALLOCATOR(scoba, (fleet::allocation::AllocatorInfo{
                                    "scoba",
                                    "SCoBA: per-robot policy trees, conflict-based search across robots (certifiable)",
                                    0, false, [] { return std::make_unique<fleet::allocation::ScobaAllocator>(); }}));
