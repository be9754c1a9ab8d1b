#include "allocation/scoba/PolicySearch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <tuple>

namespace fleet
{
    namespace allocation
    {
        namespace scoba
        {
            namespace
            {
                /** Values within this (relative) tolerance are ties; far below any utility difference that matters,
                    far above the rounding of sums of a few hundred terms. */
                double tolerance(double v)
                {
                    return 1e-12 * (1.0 + std::abs(v));
                }
            }  // namespace

            std::size_t PolicySearch::KeyHash::operator()(const Key &k) const
            {
                auto mix = [](std::uint64_t x) {  // splitmix64 finaliser
                    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
                    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
                    return x ^ (x >> 31);
                };
                std::uint64_t bits;
                std::memcpy(&bits, &k.t, sizeof bits);
                const std::uint64_t place = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.loc)) << 32) |
                                            static_cast<std::uint32_t>(k.profile);
                return static_cast<std::size_t>(mix(bits ^ mix(place ^ mix(k.remaining.hash()))));
            }

            PolicySearch::PolicySearch(const AllocationProblem &problem) : problem_(problem)
            {
                // Admissible test, tabulated per (location, task): with the triangle inequality no later route
                // reaches j sooner than the direct fastest leg; without it, no leg into j is faster than
                // fastestInto(j). j can be on time from (l, t) only if t <= d_j - Delta_j - fastest leg (and
                // r_j + Delta_j <= d_j).
                const std::size_t n = problem.robotCount(), m = problem.taskCount();
                latestDeparture_.assign((n + m) * m, -std::numeric_limits<double>::infinity());
                for (std::size_t l = 0; l < n + m; ++l)
                {
                    const int loc = static_cast<int>(l) - static_cast<int>(n);
                    for (std::size_t j = 0; j < m; ++j)
                    {
                        const Task &task = problem.task(j);
                        double tau = travel(loc, 0, j);
                        if (!problem.metric())
                            tau = std::min(tau, problem.fastestInto(j));
                        if (task.release + task.duration <= task.deadline)
                        {
                            // widened by a rounding margin: a looser test stays admissible
                            const double latest = task.deadline - task.duration - problem.model().fastestScale() * tau;
                            latestDeparture_[l * m + j] = latest + 1e-9 * (1.0 + std::abs(latest));
                        }
                    }
                }
                // Per location, tasks by latest departure (descending) and the prefix sets: the tasks still
                // possibly on time from (l, t) are the prefix of those with latest departure >= t.
                sortedLatest_.resize(n + m);
                prefixSets_.resize(n + m);
                for (std::size_t l = 0; l < n + m; ++l)
                {
                    std::vector<std::size_t> order(m);
                    for (std::size_t j = 0; j < m; ++j)
                        order[j] = j;
                    const double *row = &latestDeparture_[l * m];
                    std::stable_sort(order.begin(), order.end(),
                                     [row](std::size_t a, std::size_t b) { return row[a] > row[b]; });
                    TaskSet prefix(m);
                    prefixSets_[l].push_back(prefix);
                    for (std::size_t j : order)
                    {
                        sortedLatest_[l].push_back(row[j]);
                        prefix.set(j);
                        prefixSets_[l].push_back(prefix);
                    }
                }
            }

            const TaskSet &PolicySearch::possiblyOnTimeSet(int loc, double t) const
            {
                const std::size_t l = static_cast<std::size_t>(loc + static_cast<int>(problem_.robotCount()));
                const auto &latest = sortedLatest_[l];  // descending
                const auto count = std::upper_bound(latest.begin(), latest.end(), t, std::greater<double>()) -
                                   latest.begin();  // entries >= t
                return prefixSets_[l][static_cast<std::size_t>(count)];
            }

            double PolicySearch::travel(int loc, std::size_t robot, std::size_t j) const
            {
                (void)robot;
                return loc < 0 ? problem_.robotToTask(static_cast<std::size_t>(-loc - 1), j)
                               : problem_.taskToTask(static_cast<std::size_t>(loc), j);
            }

            double PolicySearch::earliestStart(int loc, std::size_t robot, double t, std::size_t j) const
            {
                return std::max(problem_.task(j).release, t + problem_.model().fastestScale() * travel(loc, robot, j));
            }

            bool PolicySearch::possiblyOnTime(int loc, std::size_t robot, double t, std::size_t j) const
            {
                (void)robot;
                return t <= latestDeparture_[static_cast<std::size_t>(loc + static_cast<int>(problem_.robotCount())) *
                                                 problem_.taskCount() +
                                             j];
            }

            PolicySearch::Key PolicySearch::rootKey(std::size_t robot, const TaskSet &allowed)
            {
                Key k{-static_cast<int>(robot) - 1, problem_.robotStartTime(robot),
                      problem_.hasRobotSpecificSuccess() ? static_cast<int>(robot) : 0, TaskSet(problem_.taskCount())};
                allowed.forEach([&](std::size_t j) {
                    if (problem_.success(robot, j) * problem_.task(j).utility > 0.0 &&
                        possiblyOnTime(k.loc, robot, k.t, j))
                        k.remaining.set(j);
                });
                return k;
            }

            PolicySearch::Key PolicySearch::successor(const Key &k, std::size_t robot, std::size_t j, double t) const
            {
                (void)robot;
                Key next{static_cast<int>(j), t, k.profile, k.remaining};
                next.remaining &= possiblyOnTimeSet(next.loc, t);
                next.remaining.reset(j);
                return next;
            }

            std::vector<PolicySearch::Outcome> PolicySearch::outcomes(const Key &k, std::size_t robot,
                                                                      std::size_t j) const
            {
                std::vector<Outcome> out;
                const Task &task = problem_.task(j);
                const double p = problem_.success(robot, j);
                const double tau = travel(k.loc, robot, j);
                for (const auto &o : problem_.model().outcomes())
                {
                    const double arrival = k.t + o.scale * tau;
                    const double start = std::max(task.release, arrival);
                    if (start + task.duration <= task.deadline)
                    {
                        if (p > 0.0)
                            out.push_back({o.probability * p, arrival, start, start + task.duration, true, true});
                        if (p < 1.0)
                            out.push_back({o.probability * (1.0 - p), arrival, start,
                                           start + problem_.failureDuration(j), true, false});
                    }
                    else
                        out.push_back({o.probability, arrival, arrival, arrival, false, false});
                }
                return out;
            }

            double PolicySearch::bound(const Key &k, std::size_t robot) const
            {
                double ub = 0.0;
                k.remaining.forEach(
                    [&](std::size_t j) { ub += problem_.success(robot, j) * problem_.task(j).utility; });
                return ub;
            }

            double PolicySearch::actionValue(const Key &k, std::size_t robot, std::size_t j, bool useBound)
            {
                double q = 0.0;
                for (const Outcome &o : outcomes(k, robot, j))
                {
                    const Key next = successor(k, robot, j, o.freeAt);
                    const double future = useBound ? bound(next, robot) : solve(next, robot).value;
                    q += o.probability * ((o.success ? problem_.task(j).utility : 0.0) + future);
                }
                return q;
            }

            const PolicySearch::Entry &PolicySearch::solve(const Key &k, std::size_t robot)
            {
                const auto found = memo_.find(k);
                if (found != memo_.end())
                    return found->second;
                if (memo_.size() >= stateCap_)
                    throw StateCapReached();
                struct Candidate
                {
                    double bound;
                    double start;
                    std::size_t task;
                };
                std::vector<Candidate> candidates;
                k.remaining.forEach([&](std::size_t j) {
                    const Task &task = problem_.task(j);
                    const double start = earliestStart(k.loc, robot, k.t, j);
                    if (start + task.duration <= task.deadline)  // on time in the fastest outcome
                        candidates.push_back({actionValue(k, robot, j, true), start, j});
                });
                std::sort(candidates.begin(), candidates.end(), [](const Candidate &a, const Candidate &b) {
                    return std::make_tuple(-a.bound, a.start, a.task) < std::make_tuple(-b.bound, b.start, b.task);
                });
                Entry best{0.0, -1};
                double bestStart = std::numeric_limits<double>::infinity();
                for (const Candidate &c : candidates)
                {
                    if (c.bound < best.value - tolerance(best.value))
                        break;  // sorted by bound: nothing later can win, not even on a tie
                    const double q = actionValue(k, robot, c.task, false);
                    const bool better = q > best.value + tolerance(best.value);
                    const bool tieWins = q >= best.value - tolerance(best.value) &&
                                         std::make_pair(c.start, static_cast<int>(c.task)) <
                                             std::make_pair(bestStart, best.action);
                    if (better || tieWins)
                    {
                        best = {q, static_cast<int>(c.task)};
                        bestStart = c.start;
                    }
                }
                if (bound(k, robot) < best.value - tolerance(best.value))
                    ++boundViolations_;
                return memo_.emplace(k, best).first->second;
            }

            double PolicySearch::value(std::size_t robot, const TaskSet &allowed)
            {
                return solve(rootKey(robot, allowed), robot).value;
            }

            TaskSet PolicySearch::feasibleFromStart(std::size_t robot)
            {
                TaskSet all(problem_.taskCount());
                for (std::size_t j = 0; j < problem_.taskCount(); ++j)
                    all.set(j);
                return rootKey(robot, all).remaining;
            }

            TaskSet PolicySearch::used(std::size_t robot, const TaskSet &allowed)
            {
                TaskSet out(problem_.taskCount());
                std::unordered_map<Key, bool, KeyHash> visited;
                std::vector<Key> stack{rootKey(robot, allowed)};
                while (!stack.empty())
                {
                    Key k = std::move(stack.back());
                    stack.pop_back();
                    if (!visited.emplace(k, true).second)
                        continue;
                    const int act = solve(k, robot).action;
                    if (act < 0)
                        continue;
                    const std::size_t j = static_cast<std::size_t>(act);
                    out.set(j);
                    for (const Outcome &o : outcomes(k, robot, j))
                        if (o.probability > 0.0)
                            stack.push_back(successor(k, robot, j, o.freeAt));
                }
                return out;
            }

            std::vector<int> PolicySearch::nominalRoute(std::size_t robot, const TaskSet &allowed)
            {
                std::vector<int> route;
                const double nominalScale = problem_.model().outcomes()[problem_.model().nominalIndex()].scale;
                Key k = rootKey(robot, allowed);
                for (int act = solve(k, robot).action; act >= 0; act = solve(k, robot).action)
                {
                    const std::size_t j = static_cast<std::size_t>(act);
                    route.push_back(act);
                    const Task &task = problem_.task(j);
                    const double arrival = k.t + nominalScale * travel(k.loc, robot, j);
                    const double start = std::max(task.release, arrival);
                    double freeAt = arrival;  // a late arrival frees the robot on arrival
                    if (start + task.duration <= task.deadline)
                        freeAt = problem_.success(robot, j) > 0.0 ? start + task.duration
                                                                   : start + problem_.failureDuration(j);
                    k = successor(k, robot, j, freeAt);
                }
                return route;
            }

            PolicyTree PolicySearch::tree(std::size_t robot, const TaskSet &allowed, std::size_t maxNodes)
            {
                PolicyTree tree;
                tree.robot = problem_.robot(robot).id;
                std::unordered_map<Key, int, KeyHash> index;
                std::vector<Key> keys;
                auto nodeFor = [&](const Key &k) -> int {
                    const auto it = index.find(k);
                    if (it != index.end())
                        return it->second;
                    if (tree.nodes.size() >= maxNodes)
                    {
                        tree.truncated = true;
                        return -1;
                    }
                    const Entry &e = solve(k, robot);
                    PolicyNode node;
                    node.task = e.action < 0 ? -1 : problem_.task(static_cast<std::size_t>(e.action)).id;
                    node.time = k.t;
                    node.value = e.value;
                    tree.nodes.push_back(node);
                    keys.push_back(k);
                    index.emplace(k, static_cast<int>(tree.nodes.size() - 1));
                    return static_cast<int>(tree.nodes.size() - 1);
                };
                nodeFor(rootKey(robot, allowed));
                for (std::size_t n = 0; n < tree.nodes.size(); ++n)  // breadth first; nodes grows as we go
                {
                    const Key k = keys[n];
                    const int act = solve(k, robot).action;
                    if (act < 0)
                        continue;
                    const std::size_t j = static_cast<std::size_t>(act);
                    for (const Outcome &o : outcomes(k, robot, j))
                    {
                        if (!(o.probability > 0.0))
                            continue;
                        const Key next = successor(k, robot, j, o.freeAt);
                        const int child = solve(next, robot).action < 0 ? -1 : nodeFor(next);
                        tree.nodes[n].branches.push_back(
                            {o.probability, o.arrival, o.start, o.freeAt, o.onTime, o.success, child});
                    }
                }
                tree.value = tree.nodes.empty() ? 0.0 : tree.nodes[0].value;
                return tree;
            }
        }  // namespace scoba
    }  // namespace allocation
}  // namespace fleet
