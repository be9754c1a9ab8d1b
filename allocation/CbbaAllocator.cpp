#include "allocation/CbbaAllocator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "allocation/AllocatorRegistry.h"
#include "allocation/RouteEvaluation.h"
#include "core/Error.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            constexpr double kNoPath = -std::numeric_limits<double>::infinity();

            struct Agent
            {
                std::vector<int> bundle;  ///< in the order added
                std::vector<int> path;    ///< in the order served
                std::vector<double> bids;

                /** Drops the tasks added after the first \e keep, from the path too (the others keep their order). */
                void truncate(std::size_t keep)
                {
                    for (std::size_t k = keep; k < bundle.size(); ++k)
                        path.erase(std::find(path.begin(), path.end(), bundle[k]));
                    bundle.resize(keep);
                    bids.resize(keep);
                }
            };

            /** Time-discounted path scores of one robot. score() walks a whole path; the insertion queries use
                the tables of the current path (prepare()): inserting j before position q delays task k >= q by
                max(0, delta - (waits of q..k)), with delta the delay at q, so its feasibility is one comparison
                with a suffix minimum and its score change two prefix-sum differences (after a binary search for
                the tasks still delayed), O(log L) per position instead of O(L). Without the triangle inequality an
                insertion may advance later tasks; those positions are scored by the walk. */
            class Scorer
            {
            public:
                Scorer(const AllocationProblem &p, std::size_t robot, double discountTime)
                    : p_(p)
                    , robot_(robot)
                    , discountTime_(discountTime)
                    , releaseFinish_(p.taskCount())
                    , releaseReward_(p.taskCount())
                {
                    for (std::size_t j = 0; j < p.taskCount(); ++j)
                    {
                        releaseFinish_[j] = p.task(j).release + p.task(j).duration;
                        releaseReward_[j] = reward(j, releaseFinish_[j]);
                    }
                }
                /** Time-discounted score of a path, or kNoPath if a task misses its window. */
                double score(const std::vector<int> &path) const
                {
                    double t = p_.robotStartTime(robot_);
                    double s = 0.0;
                    for (std::size_t k = 0; k < path.size(); ++k)
                    {
                        const std::size_t j = static_cast<std::size_t>(path[k]);
                        const double tau = k == 0 ? p_.robotToTask(robot_, j)
                                                  : p_.taskToTask(static_cast<std::size_t>(path[k - 1]), j);
                        const Task &task = p_.task(j);
                        const double finish = std::max(task.release, t + tau) + task.duration;
                        if (!(finish <= task.deadline))
                            return kNoPath;
                        s += reward(j, finish);
                        t = finish;
                    }
                    return s;
                }
                /** Tabulates \e path (feasible) for the insertion queries. Entries before \e from are kept: the
                    caller guarantees that path[0..from) is unchanged since the last call (the same values). */
                void prepare(const std::vector<int> &path, std::size_t from = 0)
                {
                    const std::size_t L = path.size();
                    path_ = &path;
                    arrival_.resize(L);
                    finish_.resize(L);
                    waits_.resize(L + 1);  // waits_[k]: waits of tasks 0..k-1
                    rewardSum_.resize(L + 1);
                    shiftedSum_.resize(L + 1);
                    suffixRoom_.assign(L + 1, std::numeric_limits<double>::infinity());
                    from = std::min(from, L);
                    waits_[0] = rewardSum_[0] = shiftedSum_[0] = 0.0;
                    double t = from == 0 ? p_.robotStartTime(robot_) : finish_[from - 1];
                    for (std::size_t k = from; k < L; ++k)
                    {
                        const std::size_t j = static_cast<std::size_t>(path[k]);
                        const Task &task = p_.task(j);
                        arrival_[k] = t + leg(k == 0 ? -1 : path[k - 1], j);
                        const double start = std::max(task.release, arrival_[k]);
                        finish_[k] = start + task.duration;
                        waits_[k + 1] = waits_[k] + (start - arrival_[k]);
                        rewardSum_[k + 1] = rewardSum_[k] + reward(j, finish_[k]);
                        // reward * exp(waits / D), written so that the exponent is never positive
                        shiftedSum_[k + 1] = shiftedSum_[k] + reward(j, finish_[k] - waits_[k + 1]);
                        t = finish_[k];
                    }
                    base_ = rewardSum_[L];
                    for (std::size_t k = L; k-- > 0;)
                        suffixRoom_[k] =
                            std::min(suffixRoom_[k + 1],
                                     p_.task(static_cast<std::size_t>(path[k])).deadline - finish_[k] + waits_[k + 1]);
                    latestArrival_.resize(L);
                    for (std::size_t k = 0; k < L; ++k)
                        latestArrival_[k] = arrival_[k] + (suffixRoom_[k] - waits_[k]);
                }
                /** Upper bound on the marginal gain of any insertion of j: its reward at the earliest finish (with
                    the triangle inequality no path reaches j before the direct leg). */
                double gainBound(int j) const
                {
                    const std::size_t jj = static_cast<std::size_t>(j);
                    const Task &task = p_.task(jj);
                    const double leg = p_.metric() ? p_.robotToTask(robot_, jj) : 0.0;
                    return reward(jj, std::max(task.release, p_.robotStartTime(robot_) + leg) + task.duration);
                }
                /** True when \e gain, the best insertion of j into the path, is j's reward at r_j + Delta_j with
                    no task delayed: with the triangle inequality no path does better, and inserting a task after
                    that position leaves it the best (first) one. */
                bool unbeatable(std::size_t j, double gain) const
                {
                    return gain == releaseReward_[j] && p_.metric();
                }
                /** Best marginal gain of inserting j into the prepared path, and where. */
                std::pair<double, std::size_t> bestInsertion(int j) const
                {
                    const std::vector<int> &path = *path_;
                    const std::size_t L = path.size();
                    const std::size_t jj = static_cast<std::size_t>(j);
                    const Task &task = p_.task(jj);
                    double bestGain = kNoPath;
                    std::size_t where = 0;
                    double t = p_.robotStartTime(robot_);
                    // Positions further on finish j no earlier than max(r_j, t) + Delta_j (t grows with q): once
                    // that misses the deadline, or its reward cannot beat the best gain, no later one does.
                    const double weight = p_.success(robot_, jj) * task.utility;
                    double latestUseful = task.deadline - task.duration;
                    double undelayedFinish = std::numeric_limits<double>::infinity();  // of a best gain
                    // Inserting j before task q delays it by delta >= r_j + Delta_j - arrival_q: positions whose
                    // latest arrival is earlier (by more than any rounding) are infeasible. Latest arrivals do not
                    // decrease along the path, so they are a prefix.
                    const double earliestFinish = releaseFinish_[jj];
                    const std::size_t first = static_cast<std::size_t>(
                        std::lower_bound(latestArrival_.begin(), latestArrival_.end(),
                                         earliestFinish - kSkipMargin * (1.0 + std::abs(earliestFinish))) -
                        latestArrival_.begin());
                    for (std::size_t q = first; q <= L; ++q)
                    {
                        if (q > 0)
                            t = finish_[q - 1];
                        if (std::max(task.release, t) > latestUseful)
                            break;
                        const double finish =
                            std::max(task.release, t + leg(q == 0 ? -1 : path[q - 1], jj)) + task.duration;
                        if (!(finish <= task.deadline) || finish - task.duration > latestUseful)
                            continue;  // late, or its reward alone cannot beat the best gain
                        // A position that delays nothing earns j's reward at its finish; it cannot beat a best
                        // gain of that kind at an earlier or equal finish (the reward decreases with the finish),
                        // so its reward is computed only when it might.
                        bool undelayed = q == L;
                        double gain = 0.0;
                        if (q < L)
                        {
                            const double delta = finish + leg(j, static_cast<std::size_t>(path[q])) - arrival_[q];
                            if (delta < 0.0)
                                gain = walkGain(j, q);
                            else
                            {
                                if (delta > suffixRoom_[q] - waits_[q] - kMargin * (1.0 + std::abs(finish)))
                                    continue;  // a later task would miss its window (with a rounding margin)
                                // task q's wait absorbs the delay: nothing later moves
                                undelayed = !(waits_[q + 1] < waits_[q] + delta);
                                if (!undelayed)
                                {
                                    // tasks q..e-1 are delayed: waits_[k + 1] - waits_[q] < delta (e > q)
                                    const auto end = std::lower_bound(waits_.begin() + static_cast<long>(q) + 1,
                                                                      waits_.end(), waits_[q] + delta);
                                    const std::size_t e = static_cast<std::size_t>(end - waits_.begin()) - 1;
                                    gain = rewardAt(jj, finish) + (std::exp(-(delta + waits_[q]) / discountTime_) *
                                                                       (shiftedSum_[e] - shiftedSum_[q]) -
                                                                   (rewardSum_[e] - rewardSum_[q]));
                                }
                            }
                            if (!undelayed && gain == kNoPath)
                                continue;
                        }
                        if (undelayed)
                        {
                            if (finish >= undelayedFinish)
                                continue;
                            gain = rewardAt(jj, finish);
                        }
                        if (gain > bestGain)
                        {
                            bestGain = gain;
                            where = q;
                            if (undelayed)
                                undelayedFinish = finish;
                            // No finish precedes r_j + Delta_j and, with the triangle inequality, no insertion
                            // advances a later task: nothing beats j's reward at that finish.
                            if (unbeatable(jj, gain))
                                break;
                            if (gain > 0.0)  // reward(finish) > gain needs finish < now - D ln(gain / (p u))
                                latestUseful =
                                    std::min(latestUseful, p_.now() - discountTime_ * std::log(gain / weight) +
                                                               kMargin - task.duration);
                        }
                    }
                    return {bestGain, where};
                }

            private:
                static constexpr double kMargin = 1e-9;
                static constexpr double kSkipMargin = 1e-6;  ///< far above the rounding of a path's times

                /** reward(), from the table when the release binds. */
                double rewardAt(std::size_t j, double finish) const
                {
                    return finish == releaseFinish_[j] ? releaseReward_[j] : reward(j, finish);
                }
                double reward(std::size_t j, double finish) const
                {
                    return p_.success(robot_, j) * p_.task(j).utility * std::exp(-(finish - p_.now()) / discountTime_);
                }
                /** Nominal leg from task \e from (-1: the robot's start) to task \e j. */
                double leg(int from, std::size_t j) const
                {
                    return from < 0 ? p_.robotToTask(robot_, j) : p_.taskToTask(static_cast<std::size_t>(from), j);
                }
                /** Gain of inserting j at q by scoring the whole new path (kNoPath if infeasible). */
                double walkGain(int j, std::size_t q) const
                {
                    std::vector<int> trial(*path_);
                    trial.insert(trial.begin() + static_cast<long>(q), j);
                    const double s = score(trial);
                    return s == kNoPath ? kNoPath : s - base_;
                }

                const AllocationProblem &p_;
                std::size_t robot_;
                double discountTime_;
                const std::vector<int> *path_{nullptr};
                double base_{0.0};
                /** Per task, the finish when the release binds and its reward (the usual case on loose windows). */
                std::vector<double> releaseFinish_, releaseReward_;
                std::vector<double> arrival_, finish_, waits_, rewardSum_, shiftedSum_, suffixRoom_;
                std::vector<double> latestArrival_;  ///< latest arrival at task k that keeps the path on time
            };
        }  // namespace

        CbbaAllocator::CbbaAllocator()
        {
            // time constant of the bid discount, s (0 = the horizon)
            declareParam<double>(
                "discount_time", [this](double v) { discountTime_ = v; }, [this] { return discountTime_; },
                "0.:1.:1e6");
            // bundle/consensus rounds at most
            declareParam<int>(
                "max_iterations", [this](int v) { maxIterations_ = v; },
                [this] { return static_cast<int>(maxIterations_); }, "1:100:1000000");
            // tasks per bundle (0 = no limit)
            declareParam<int>(
                "max_bundle", [this](int v) { maxBundle_ = v; }, [this] { return static_cast<int>(maxBundle_); },
                "0:1:100000");
        }

        AllocationResult CbbaAllocator::allocate(const AllocationProblem &problem)
        {
            const auto clockStart = std::chrono::steady_clock::now();
            const std::size_t n = problem.robotCount();
            const std::size_t m = problem.taskCount();
            double horizon = 1.0;
            for (std::size_t j = 0; j < m; ++j)
                horizon = std::max(horizon, problem.task(j).deadline - problem.now());
            const double discount = discountTime_ > 0.0 ? discountTime_ : horizon;
            std::vector<Scorer> scorers;
            // Per robot, the tasks by their gain bound, descending (ties: index): the bundle step stops scanning
            // at the first bound that cannot beat the best bid found.
            std::vector<std::vector<std::pair<double, std::size_t>>> byBound(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                scorers.emplace_back(problem, i, discount);
                for (std::size_t j = 0; j < m; ++j)
                    byBound[i].emplace_back(scorers[i].gainBound(static_cast<int>(j)), j);
                std::stable_sort(byBound[i].begin(), byBound[i].end(),
                                 [](const auto &a, const auto &b) { return a.first > b.first; });
            }

            std::vector<Agent> agents(n);
            std::vector<double> winningBid(m, 0.0);
            std::vector<int> winner(m, -1);
            std::size_t iterations = 0;
            bool converged = false;
            // ceiling[i][j]: an upper bound on robot i's bid for j on its current path, from the last scan of its
            // bundle phase (0: it cannot bid). A robot whose bundle the consensus left alone and whose ceilings
            // outbid no winning bid would add nothing: its phase 1 is skipped.
            std::vector<std::vector<double>> ceiling(n, std::vector<double>(m, 0.0));
            std::vector<char> touched(n, 1);
            auto outbids = [&](std::size_t i, std::size_t j, double bid, const std::vector<double> &seenBid,
                               const std::vector<int> &seenWinner) {
                return bid > seenBid[j] ||
                       (bid == seenBid[j] && seenWinner[j] >= 0 && static_cast<int>(i) < seenWinner[j]);
            };
            bool outOfTime = false;
            const double limit = callLimit(0.0);
            const auto deadline =
                limit > 0.0
                    ? std::min(deadline_, clockStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                           std::chrono::duration<double>(limit)))
                    : deadline_;
            // Phase 1 for robot i: grow its bundle greedily against the winning bids seen; true if it added a task.
            // The deadline is read before every task added: past it, outOfTime is set and the bundle is left as it
            // is.
            const std::size_t full =
                maxBundle_ > 0.0 ? static_cast<std::size_t>(maxBundle_) : std::numeric_limits<std::size_t>::max();
            auto buildBundle =
                [&](std::size_t i, const std::vector<double> &seenBid, const std::vector<int> &seenWinner)
            {
                Agent &a = agents[i];
                bool added = false;
                touched[i] = 0;
                std::vector<double> &ceil = ceiling[i];
                std::vector<char> held(m, 0);
                std::size_t unchanged = 0;  // path[0..unchanged) as the scorer last saw it
                // Per task, its best insertion while it stays the best any path can offer (unbeatable()).
                std::vector<std::optional<std::pair<double, std::size_t>>> kept(m);
                for (int b : a.bundle)
                    held[static_cast<std::size_t>(b)] = 1;
                while (a.bundle.size() < full)
                {
                    if (std::chrono::steady_clock::now() > deadline)
                    {
                        outOfTime = true;
                        return added;
                    }
                    std::fill(ceil.begin(), ceil.end(), 0.0);
                    scorers[i].prepare(a.path, unchanged);
                    int pick = -1;
                    double pickBid = 0.0;
                    std::size_t pickPos = 0;
                    const double cap = a.bids.empty() ? std::numeric_limits<double>::infinity() : a.bids.back();
                    for (const auto &entry : byBound[i])
                    {
                        // no insertion gains more than j's reward at its earliest finish
                        const double bidBound = std::min(entry.first, cap);
                        if (!(bidBound > 0.0) || !(bidBound > pickBid))
                            break;
                        const std::size_t j = entry.second;
                        if (held[j])
                            continue;
                        ceil[j] = bidBound;
                        if (bidBound < seenBid[j])
                            continue;
                        if (!kept[j])
                            kept[j] = scorers[i].bestInsertion(static_cast<int>(j));
                        const auto ins = *kept[j];
                        if (!scorers[i].unbeatable(j, ins.first))
                            kept[j].reset();
                        const double bid = std::min(ins.first, cap);
                        ceil[j] = std::max(bid, 0.0);
                        if (!(bid > 0.0))
                            continue;
                        if (outbids(i, j, bid, seenBid, seenWinner) && bid > pickBid)
                        {
                            pick = static_cast<int>(j);
                            pickBid = bid;
                            pickPos = ins.second;
                        }
                    }
                    if (pick < 0)
                        break;
                    a.bundle.push_back(pick);
                    a.bids.push_back(pickBid);
                    a.path.insert(a.path.begin() + static_cast<long>(pickPos), pick);
                    unchanged = pickPos;
                    // An unbeatable insertion before the new task keeps its place, finish and zero delay.
                    for (auto &k : kept)
                        if (k && k->second >= pickPos)
                            k.reset();
                    held[static_cast<std::size_t>(pick)] = 1;
                    added = true;
                }
                if (a.bundle.size() >= full)
                    std::fill(ceil.begin(), ceil.end(), 0.0);  // full: it bids on nothing more

                return added;
            };
            while (!converged && iterations < static_cast<std::size_t>(maxIterations_))
            {
                if (iterations > 0 && std::chrono::steady_clock::now() > deadline)
                {
                    outOfTime = true;
                    break;
                }
                ++iterations;
                const std::vector<double> seenBid = winningBid;  // synchronous: all bid on the last consensus
                const std::vector<int> seenWinner = winner;
                bool changed = false;
                // Phase 1: bundle construction. A round the deadline stops part way is undone: the bundles of the
                // last consensus are disjoint, and the robots built before the cut would otherwise keep every task
                // they bid for (in the first round, all of them).
                std::vector<std::size_t> consensusSize(n);
                for (std::size_t i = 0; i < n; ++i)
                    consensusSize[i] = agents[i].bundle.size();
                for (std::size_t i = 0; i < n && !outOfTime; ++i)
                {
                    if (!touched[i])
                    {
                        bool mayAdd = false;
                        for (std::size_t j = 0; j < m && !mayAdd; ++j)
                            mayAdd = ceiling[i][j] > 0.0 && outbids(i, j, ceiling[i][j], seenBid, seenWinner);
                        if (!mayAdd)
                            continue;
                    }
                    changed = buildBundle(i, seenBid, seenWinner) || changed;
                }
                if (outOfTime)
                {
                    for (std::size_t i = 0; i < n; ++i)
                        agents[i].truncate(consensusSize[i]);
                    break;
                }
                // Phase 2: consensus over the fully connected network.
                std::fill(winningBid.begin(), winningBid.end(), 0.0);
                std::fill(winner.begin(), winner.end(), -1);
                for (std::size_t i = 0; i < n; ++i)
                    for (std::size_t k = 0; k < agents[i].bundle.size(); ++k)
                    {
                        const std::size_t j = static_cast<std::size_t>(agents[i].bundle[k]);
                        if (agents[i].bids[k] > winningBid[j])  // ascending i: ties keep the smaller id
                        {
                            winningBid[j] = agents[i].bids[k];
                            winner[j] = static_cast<int>(i);
                        }
                    }
                for (std::size_t i = 0; i < n; ++i)
                {
                    Agent &a = agents[i];
                    std::size_t keep = 0;
                    while (keep < a.bundle.size() &&
                           winner[static_cast<std::size_t>(a.bundle[keep])] == static_cast<int>(i))
                        ++keep;
                    if (keep == a.bundle.size())
                        continue;
                    changed = true;
                    touched[i] = 1;
                    for (std::size_t k = keep; k < a.bundle.size(); ++k)
                    {
                        const std::size_t j = static_cast<std::size_t>(a.bundle[k]);
                        if (winner[j] == static_cast<int>(i))
                        {
                            winner[j] = -1;  // released: it was added after a lost task
                            winningBid[j] = 0.0;
                        }
                    }
                    a.truncate(keep);
                }
                converged = !changed;
            }
            if (outOfTime)
            {
                // Cut short: one step of the sequential greedy auction whose allocation CBBA converges to (Choi,
                // Brunet, How 2009): every robot bids for the tasks nobody holds, and the highest bids win, one task
                // more per robot at most (ties: robot, then task), so that a nearer robot keeps winning the task
                // and the plan is not left with the released tasks. Lazily: each robot's best bid is found by the
                // scan by bid bound of its bundle step, and found again only when another robot has taken its task
                // (a robot's bids do not change while its path does not). This is what the allocation may take
                // past its deadline.
                struct Offer
                {
                    double bid;
                    std::size_t robot, task, position;
                };
                const auto before = [](const Offer &x, const Offer &y)
                { return x.bid != y.bid ? x.bid > y.bid : (x.robot != y.robot ? x.robot < y.robot : x.task < y.task); };
                const auto bestOffer = [&](std::size_t i, Offer &offer)
                {
                    const Agent &a = agents[i];
                    const double cap = a.bids.empty() ? std::numeric_limits<double>::infinity() : a.bids.back();
                    bool found = false;
                    for (const auto &entry : byBound[i])
                    {
                        const double bidBound = std::min(entry.first, cap);
                        if (!(bidBound > 0.0) || (found && bidBound < offer.bid))
                            break;
                        const std::size_t j = entry.second;
                        if (winner[j] >= 0)
                            continue;
                        const auto ins = scorers[i].bestInsertion(static_cast<int>(j));
                        const Offer o{std::min(ins.first, cap), i, j, ins.second};
                        if (o.bid > 0.0 && (!found || before(o, offer)))
                        {
                            offer = o;
                            found = true;
                        }
                    }
                    return found;
                };
                const auto later = [&](const Offer &x, const Offer &y) { return before(y, x); };
                std::priority_queue<Offer, std::vector<Offer>, decltype(later)> offers(later);
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (agents[i].bundle.size() >= full)
                        continue;
                    scorers[i].prepare(agents[i].path, 0);
                    Offer o{};
                    if (bestOffer(i, o))
                        offers.push(o);
                }
                while (!offers.empty())
                {
                    const Offer o = offers.top();
                    offers.pop();
                    if (winner[o.task] >= 0)
                    {
                        Offer again{};
                        if (bestOffer(o.robot, again))
                            offers.push(again);
                        continue;
                    }
                    Agent &a = agents[o.robot];
                    a.bundle.push_back(static_cast<int>(o.task));
                    a.bids.push_back(o.bid);
                    a.path.insert(a.path.begin() + static_cast<long>(o.position), static_cast<int>(o.task));
                    winner[o.task] = static_cast<int>(o.robot);
                }
            }
            // Bundles are disjoint after every consensus phase; drop any task a shortened path no longer reaches
            // in time (possible only without the triangle inequality).
            std::vector<std::vector<int>> routes(n);
            for (std::size_t i = 0; i < n; ++i)
                for (int j : agents[i].path)
                {
                    routes[i].push_back(j);
                    if (scorers[i].score(routes[i]) == kNoPath)
                        routes[i].pop_back();
                }
            AllocationResult result = routeResult(name(), problem, routes);
            result.nodesExpanded = iterations;
            result.clockStopped = outOfTime;
            if (outOfTime)
                result.note = "stopped at the caller's deadline before convergence";
            else if (!converged)
                result.note = "stopped at max_iterations before convergence";
            result.runtimeSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
            return result;
        }
    }  // namespace allocation
}  // namespace fleet

FLEET_REGISTER_ALLOCATOR(cbba, (fleet::allocation::AllocatorInfo{
                                   "cbba", "CBBA: consensus-based bundle auction over nominal schedules", 0, false,
                                   [] { return std::make_unique<fleet::allocation::CbbaAllocator>(); }}));
