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
                // Per location, tasks by latest departure (descending) and the prefix sets, built on the
                // location's first use: (robots + tasks) x tasks sets up front took seconds and gigabytes at
                // 1000 robots and tasks, where the search visits few of the locations.
                sortedLatest_.resize(n + m);
                prefixSets_.resize(n + m);
                buildCapacityBound();
            }

            const TaskSet &PolicySearch::possiblyOnTimeSet(int loc, double t) const
            {
                const std::size_t l = static_cast<std::size_t>(loc + static_cast<int>(problem_.robotCount()));
                const std::size_t m = problem_.taskCount();
                std::vector<TaskSet> &prefixes = prefixSets_[l];
                std::vector<double> &latest = sortedLatest_[l];  // descending
                if (prefixes.empty())
                {
                    std::vector<std::size_t> order(m);
                    for (std::size_t j = 0; j < m; ++j)
                        order[j] = j;
                    const double *row = latestDeparture_.data() + l * m;  // no element to take when m = 0
                    std::stable_sort(order.begin(), order.end(),
                                     [row](std::size_t a, std::size_t b) { return row[a] > row[b]; });
                    TaskSet prefix(m);
                    prefixes.push_back(prefix);
                    for (std::size_t j : order)
                    {
                        latest.push_back(row[j]);
                        prefix.set(j);
                        prefixes.push_back(prefix);
                    }
                }
                const auto count = std::upper_bound(latest.begin(), latest.end(), t, std::greater<double>()) -
                                   latest.begin();  // entries >= t
                return prefixes[static_cast<std::size_t>(count)];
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
                allowed.forEach(
                    [&](std::size_t j)
                    {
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

            void PolicySearch::buildCapacityBound()
            {
                // A task i can precede j only if the earliest the robot can leave i (a failure revealed at
                // r_i + Delta^f_i, or a late arrival after d_i - Delta_i) plus the fastest leg still lets j start by
                // d_j - Delta_j. Robot starts may always precede.
                const std::size_t n = problem_.robotCount(), m = problem_.taskCount();
                const double fast = problem_.model().fastestScale();
                fastestLegIn_.assign(m, std::numeric_limits<double>::infinity());
                for (std::size_t j = 0; j < m; ++j)
                {
                    const Task &tj = problem_.task(j);
                    for (std::size_t i = 0; i < n; ++i)
                        fastestLegIn_[j] = std::min(fastestLegIn_[j], fast * problem_.robotToTask(i, j));
                    for (std::size_t i = 0; i < m; ++i)
                    {
                        const Task &ti = problem_.task(i);
                        const double leave =
                            std::min(ti.release + problem_.failureDuration(i), ti.deadline - ti.duration);
                        const double leg = fast * problem_.taskToTask(i, j);
                        if (i != j && leave + leg <= tj.deadline - tj.duration + 1e-9 * (1.0 + std::abs(tj.deadline)))
                            fastestLegIn_[j] = std::min(fastestLegIn_[j], leg);
                    }
                    if (!std::isfinite(fastestLegIn_[j]))
                        fastestLegIn_[j] = 0.0;  // j can only come first: no leg is charged (weaker, admissible)
                }
                const std::size_t profiles = problem_.hasRobotSpecificSuccess() ? n : 1;
                ratioOrder_.assign(profiles, {});
                ratioRank_.assign(profiles, {});
                weight_.assign(profiles, std::vector<double>(m, 0.0));
                for (std::size_t r = 0; r < profiles; ++r)
                {
                    std::vector<double> gain(m);
                    for (std::size_t j = 0; j < m; ++j)
                    {
                        const double p = problem_.success(r, j);
                        gain[j] = p * problem_.task(j).utility;
                        // rounded down a little: a lighter item only loosens the bound
                        weight_[r][j] =
                            std::max(0.0, (1.0 - 1e-12) * (fastestLegIn_[j] + p * problem_.task(j).duration +
                                                           (1.0 - p) * problem_.failureDuration(j)));
                        ratioOrder_[r].push_back(j);
                    }
                    const auto &w = weight_[r];
                    std::stable_sort(ratioOrder_[r].begin(), ratioOrder_[r].end(),
                                     [&](std::size_t a, std::size_t b) { return gain[a] * w[b] > gain[b] * w[a]; });
                    ratioRank_[r].resize(m);
                    for (std::size_t k = 0; k < m; ++k)
                        ratioRank_[r][ratioOrder_[r][k]] = k;
                }
                rankScratch_.assign((m + 63) / 64, 0);
                // What the first leg from each place may save against the fastest leg in (0 from a robot start,
                // whose leg is among those minimised over).
                firstLegSaving_.assign((n + m) * m, 0.0);
                for (std::size_t l = 0; l < n + m; ++l)
                {
                    const int loc = static_cast<int>(l) - static_cast<int>(n);
                    for (std::size_t j = 0; j < m; ++j)
                        firstLegSaving_[l * m + j] = std::max(0.0, fastestLegIn_[j] - fast * travel(loc, 0, j));
                }
            }

            double PolicySearch::rootBound(std::size_t robot, const TaskSet &allowed, std::vector<double> &fractions)
            {
                fractions.assign(problem_.taskCount(), 0.0);
                return bound(rootKey(robot, allowed), robot, &fractions);
            }

            double PolicySearch::bound(const Key &k, std::size_t robot, std::vector<double> *fractions) const
            {
                // Every on-time attempt of the tasks left uses, on each branch, a leg and a service inside
                // [t, latest deadline], disjoint from the others. In expectation: sum_j x_j w_j <= capacity with
                // x_j = P(j attempted on time) in [0, 1] and the value sum_j x_j p_j u_j, so the fractional
                // knapsack optimum bounds V. Only the first leg may come from the current place, not from a
                // predecessor: the capacity gets the largest such saving.
                if (k.remaining.empty())
                    return 0.0;
                const std::size_t profile = static_cast<std::size_t>(k.profile);
                const std::size_t m = problem_.taskCount();
                const double *saving =
                    &firstLegSaving_[static_cast<std::size_t>(k.loc + static_cast<int>(problem_.robotCount())) * m];
                double horizon = -std::numeric_limits<double>::infinity(), firstLegSaving = 0.0;
                std::fill(rankScratch_.begin(), rankScratch_.end(), 0);
                const std::vector<std::size_t> &rank = ratioRank_[profile];
                k.remaining.forEach(
                    [&](std::size_t j)
                    {
                        horizon = std::max(horizon, problem_.task(j).deadline);
                        firstLegSaving = std::max(firstLegSaving, saving[j]);
                        rankScratch_[rank[j] >> 6] |= std::uint64_t{1} << (rank[j] & 63);
                    });
                double capacity = horizon - k.t + firstLegSaving, ub = 0.0;
                const std::vector<std::size_t> &order = ratioOrder_[profile];
                for (std::size_t w = 0; w < rankScratch_.size(); ++w)
                    for (std::uint64_t bits = rankScratch_[w]; bits; bits &= bits - 1)
                    {  // the tasks of R in ratio order
                        const std::size_t j = order[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))];
                        const double gain = problem_.success(robot, j) * problem_.task(j).utility;
                        const double weight = weight_[profile][j];
                        if (weight > capacity)
                        {
                            if (fractions)
                                (*fractions)[j] = capacity / weight;
                            return (ub + gain * capacity / weight) * (1.0 + 1e-12);
                        }
                        if (fractions)
                            (*fractions)[j] = 1.0;
                        ub += gain;
                        capacity -= weight;
                    }
                return ub * (1.0 + 1e-12);
            }

            PolicySearch::Candidate PolicySearch::candidate(const Key &k, std::size_t robot, std::size_t j) const
            {
                Candidate c{0.0, earliestStart(k.loc, robot, k.t, j), j, {}};
                const double utility = problem_.task(j).utility;
                for (const Outcome &o : outcomes(k, robot, j))
                {
                    if (!c.branches.empty() && c.branches.back().next.t == o.freeAt && !o.success)
                    {  // a failure freeing the robot when the success does: one branch, gain p u
                        Branch &b = c.branches.back();
                        b.gain = b.gain * b.probability / (b.probability + o.probability);
                        b.probability += o.probability;
                        continue;
                    }
                    Branch b{o.probability, o.success ? utility : 0.0, successor(k, robot, j, o.freeAt), 0.0};
                    b.bound = bound(b.next, robot);
                    c.branches.push_back(std::move(b));
                }
                for (const Branch &b : c.branches)
                    c.bound += b.probability * (b.gain + b.bound);
                return c;
            }

            bool PolicySearch::evaluate(const Candidate &c, std::size_t robot, double cut, double &q)
            {
                // Star1-style chance node: each branch is searched only as far as needed to show whether the
                // expectation can exceed \e cut, with the other branches at their bounds.
                double done = 0.0, rest = c.bound;
                for (const Branch &b : c.branches)
                {
                    rest -= b.probability * (b.gain + b.bound);
                    if (done + rest + b.probability * (b.gain + b.bound) <= cut)
                    {
                        q = done + rest + b.probability * (b.gain + b.bound);
                        return false;
                    }
                    const Entry &e = solve(b.next, robot, (cut - done - rest) / b.probability - b.gain);
                    done += b.probability * (b.gain + e.value);
                    if (!e.exact)
                    {
                        q = done + std::max(0.0, rest);
                        return false;
                    }
                }
                q = done;
                return true;
            }

            const PolicySearch::Entry &PolicySearch::solve(const Key &k, std::size_t robot, double alpha)
            {
                const auto found = memo_.find(k);
                Entry *stored = found == memo_.end() ? nullptr : &found->second;  // stable across rehashing
                if (stored && (stored->exact || stored->value <= alpha))
                    return *stored;
                if (!stored && memo_.size() >= stateCap_)
                    throw StateCapReached();
                if (!stored && hasDeadline_ && (memo_.size() & 63) == 0 && std::chrono::steady_clock::now() > deadline_)
                {
                    timedOut_ = true;
                    throw StateCapReached();
                }
                std::vector<Candidate> candidates;
                k.remaining.forEach(
                    [&](std::size_t j)
                    {
                        const Task &task = problem_.task(j);
                        if (earliestStart(k.loc, robot, k.t, j) + task.duration <= task.deadline)
                            candidates.push_back(candidate(k, robot, j));  // on time in the fastest outcome
                    });
                std::sort(candidates.begin(), candidates.end(),
                          [](const Candidate &a, const Candidate &b) {
                              return std::make_tuple(-a.bound, a.start, a.task) <
                                     std::make_tuple(-b.bound, b.start, b.task);
                          });
                // Values above alpha are exact; at or below it the search may stop at an upper bound (fail low).
                Entry best{0.0, -1, true};
                double bestStart = std::numeric_limits<double>::infinity();
                double upper = 0.0;  // bound on the candidates not evaluated exactly
                bool cutByAlpha = false;
                for (const Candidate &c : candidates)
                {
                    const double threshold = std::max(best.value, alpha);
                    if (c.bound < threshold - tolerance(threshold))
                    {  // sorted by bound: nothing later can win, not even on a tie
                        upper = std::max(upper, c.bound);
                        cutByAlpha = cutByAlpha || alpha > best.value;
                        break;
                    }
                    double q = 0.0;
                    if (!evaluate(c, robot, threshold - 2.0 * tolerance(threshold), q))
                    {
                        upper = std::max(upper, q);
                        cutByAlpha = cutByAlpha || alpha > best.value;
                        continue;
                    }
                    const bool better = q > best.value + tolerance(best.value);
                    const bool tieWins =
                        q >= best.value - tolerance(best.value) &&
                        std::make_pair(c.start, static_cast<int>(c.task)) < std::make_pair(bestStart, best.action);
                    if (better || tieWins)
                    {
                        best.value = q;
                        best.action = static_cast<int>(c.task);
                        bestStart = c.start;
                    }
                }
                if (cutByAlpha && best.value <= alpha)
                    best = {std::max(best.value, upper), -1, false};
                else if (bound(k, robot) < best.value - tolerance(best.value))
                    ++boundViolations_;
                if (stored)
                    return *stored = best;
                return memo_.emplace(k, best).first->second;
            }

            double PolicySearch::value(std::size_t robot, const TaskSet &allowed)
            {
                return solve(rootKey(robot, allowed), robot, kExact).value;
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
                const Key root = rootKey(robot, allowed);
                const auto cached = usedCache_.find(root);
                if (cached != usedCache_.end())
                    return cached->second;
                TaskSet out(problem_.taskCount());
                std::unordered_map<Key, bool, KeyHash> visited;
                std::vector<Key> stack{root};
                while (!stack.empty())
                {
                    Key k = std::move(stack.back());
                    stack.pop_back();
                    if (!visited.emplace(k, true).second)
                        continue;
                    const int act = solve(k, robot, kExact).action;
                    if (act < 0)
                        continue;
                    const std::size_t j = static_cast<std::size_t>(act);
                    out.set(j);
                    for (const Outcome &o : outcomes(k, robot, j))
                        if (o.probability > 0.0)
                            stack.push_back(successor(k, robot, j, o.freeAt));
                }
                usedCache_.emplace(root, out);
                return out;
            }

            std::vector<double> PolicySearch::attemptProbabilities(std::size_t robot, const TaskSet &allowed)
            {
                // Probability mass pushed forward through the policy's states; every step removes a task from the
                // remaining set, so states taken by decreasing set size come after all their predecessors.
                std::vector<double> out(problem_.taskCount(), 0.0);
                std::vector<std::unordered_map<Key, double, KeyHash>> layers(problem_.taskCount() + 1);
                const Key root = rootKey(robot, allowed);
                layers[root.remaining.count()].emplace(root, 1.0);
                for (std::size_t size = layers.size(); size-- > 0;)
                    for (const auto &state : layers[size])
                    {
                        const int act = solve(state.first, robot, kExact).action;
                        if (act < 0)
                            continue;
                        const std::size_t j = static_cast<std::size_t>(act);
                        for (const Outcome &o : outcomes(state.first, robot, j))
                        {
                            const double mass = state.second * o.probability;
                            if (!(mass > 0.0))
                                continue;
                            if (o.onTime)
                                out[j] += mass;
                            const Key next = successor(state.first, robot, j, o.freeAt);
                            layers[next.remaining.count()][next] += mass;
                        }
                    }
                return out;
            }

            std::vector<int> PolicySearch::nominalRoute(std::size_t robot, const TaskSet &allowed)
            {
                std::vector<int> route;
                const double nominalScale = problem_.model().outcomes()[problem_.model().nominalIndex()].scale;
                Key k = rootKey(robot, allowed);
                for (int act = solve(k, robot, kExact).action; act >= 0; act = solve(k, robot, kExact).action)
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
                auto nodeFor = [&](const Key &k) -> int
                {
                    const auto it = index.find(k);
                    if (it != index.end())
                        return it->second;
                    if (tree.nodes.size() >= maxNodes)
                    {
                        tree.truncated = true;
                        return -1;
                    }
                    const Entry &e = solve(k, robot, kExact);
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
                    const int act = solve(k, robot, kExact).action;
                    if (act < 0)
                        continue;
                    const std::size_t j = static_cast<std::size_t>(act);
                    for (const Outcome &o : outcomes(k, robot, j))
                    {
                        if (!(o.probability > 0.0))
                            continue;
                        const Key next = successor(k, robot, j, o.freeAt);
                        const int child = solve(next, robot, kExact).action < 0 ? -1 : nodeFor(next);
                        tree.nodes[n].branches.push_back(
                            {o.probability, o.arrival, o.start, o.freeAt, o.onTime, o.success, child});
                    }
                }
                tree.value = tree.nodes.empty() ? 0.0 : tree.nodes[0].value;
                return tree;
            }
        }  // namespace scoba
    }      // namespace allocation
}  // namespace fleet
