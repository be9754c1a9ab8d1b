/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lns/LNS.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "core/Random.h"
#include "planners/lacam/LacamSearch.h"
#include "planners/lns/CollisionRepair.h"
#include "planners/prioritized/PrioritizedPlanning.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"

namespace fleet
{
    namespace planners
    {
        namespace
        {

            long costOf(const CellPath &p)
            {
                return static_cast<long>(p.size()) - 1;
            }

            long sumOfCosts(const std::vector<CellPath> &paths)
            {
                long soc = 0;
                for (const CellPath &p : paths)
                    soc += costOf(p);
                return soc;
            }

            /** Where the current plan's agents are: (cell, step) -> agent before arrival, and the agents that
                visit each cell (once per step spent there), kept in step with the plan. */
            class Occupancy
            {
            public:
                explicit Occupancy(int cells)
                    : goalHolder_(static_cast<std::size_t>(cells), -1), visitors_(static_cast<std::size_t>(cells))
                {
                }
                void add(int agent, const CellPath &p)
                {
                    for (std::size_t t = 0; t + 1 < p.size(); ++t)
                    {
                        at_[key(p[t], static_cast<int>(t))] = agent;
                        visitors_[static_cast<std::size_t>(p[t])].push_back(agent);
                    }
                    goalHolder_[static_cast<std::size_t>(p.back())] = agent;
                    arrival_[agent] = costOf(p);
                    visitors_[static_cast<std::size_t>(p.back())].push_back(agent);
                }
                void remove(int agent, const CellPath &p)
                {
                    for (std::size_t t = 0; t + 1 < p.size(); ++t)
                    {
                        at_.erase(key(p[t], static_cast<int>(t)));
                        eraseOne(visitors_[static_cast<std::size_t>(p[t])], agent);
                    }
                    goalHolder_[static_cast<std::size_t>(p.back())] = -1;
                    eraseOne(visitors_[static_cast<std::size_t>(p.back())], agent);
                }
                /** The agent on \e cell at step \e t, or -1. */
                int agentAt(int cell, int t) const
                {
                    const auto it = at_.find(key(cell, t));
                    if (it != at_.end())
                        return it->second;
                    const int g = goalHolder_[static_cast<std::size_t>(cell)];
                    return g >= 0 && arrival_.at(g) <= t ? g : -1;
                }
                const std::vector<int> &visitors(int cell) const
                {
                    return visitors_[static_cast<std::size_t>(cell)];
                }

            private:
                static std::uint64_t key(int cell, int t)
                {
                    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(t)) << 32) |
                           static_cast<std::uint32_t>(cell);
                }
                static void eraseOne(std::vector<int> &v, int agent)
                {
                    const auto it = std::find(v.begin(), v.end(), agent);
                    if (it != v.end())
                    {
                        *it = v.back();
                        v.pop_back();
                    }
                }
                std::unordered_map<std::uint64_t, int> at_;
                std::vector<int> goalHolder_;
                std::unordered_map<int, long> arrival_;
                std::vector<std::vector<int>> visitors_;
            };

            enum Heuristic
            {
                RandomWalk = 0,
                Intersection = 1,
                Region = 2,
                GoalCrossing = 3,
                HeuristicCount = 4
            };

            class Neighbourhoods
            {
            public:
                Neighbourhoods(const MapfInstance &inst, const std::vector<CellPath> &paths, const Occupancy &occ,
                               std::mt19937_64 &rng, std::size_t size, int walks)
                    : inst_(inst)
                    , paths_(paths)
                    , occ_(occ)
                    , rng_(rng)
                    , size_(std::min(size, inst.agentCount()))
                    , walks_(walks)
                {
                    for (int c = 0; c < inst.graph->cellCount(); ++c)
                        if (inst.graph->free(c))
                        {
                            freeCells_.push_back(c);
                            if (inst.graph->degree(c) >= 3)
                                junctions_.push_back(c);
                        }
                }

                /** The neighbourhood size from the next pick on. */
                void setSize(std::size_t size)
                {
                    size_ = std::min(size, inst_.agentCount());
                }

                /** The agents to replan, in the order to replan them when \e ordered is set (else any order). */
                std::vector<int> pick(Heuristic h, bool &ordered)
                {
                    std::vector<int> out;
                    ordered = false;
                    if (h == GoalCrossing)
                        ordered = goalCrossing(out);
                    if (!out.empty())
                        return out;
                    if (h == RandomWalk || h == GoalCrossing)
                        randomWalk(out);
                    else if (h == Intersection && !junctions_.empty())
                        byCells(out, junctionsNear(junctions_[draw(junctions_.size())]));
                    else
                        region(out);
                    return out;
                }

            private:
                std::size_t draw(std::size_t n)
                {
                    return static_cast<std::size_t>(uniformInt(rng_, 0, static_cast<int>(n) - 1));
                }
                long delay(std::size_t a) const
                {
                    return costOf(paths_[a]) - inst_.distance(a, inst_.starts[a]);
                }

                static void addUnique(std::vector<int> &out, int agent)
                {
                    if (agent >= 0 && std::find(out.begin(), out.end(), agent) == out.end())
                        out.push_back(agent);
                }

                /** The goal-crossing neighbourhood (target reasoning as in MAPF-LNS2's analysis of late arrivals):
                    the most delayed agent, not picked lately, whose goal other agents occupy after its shortest
                    arrival, first, then those agents (latest first). Its arrival cannot come before they leave the
                    goal, so it is replanned first, and they around its goal. True when filled. */
                bool goalCrossing(std::vector<int> &out)
                {
                    std::vector<int> byDelay;
                    for (std::size_t i = 0; i < paths_.size(); ++i)
                        if (delay(i) > 0 && crossingTabu_.count(static_cast<int>(i)) == 0)
                            byDelay.push_back(static_cast<int>(i));
                    std::sort(byDelay.begin(), byDelay.end(),
                              [this](int x, int y)
                              {
                                  const long dx = delay(static_cast<std::size_t>(x));
                                  const long dy = delay(static_cast<std::size_t>(y));
                                  return dx != dy ? dx > dy : x < y;
                              });
                    for (int a : byDelay)
                    {
                        crossingTabu_.insert(a);
                        const auto ua = static_cast<std::size_t>(a);
                        const int goal = inst_.goals[ua];
                        out = {a};
                        for (int t = static_cast<int>(costOf(paths_[ua])) - 1;
                             t >= inst_.distance(ua, inst_.starts[ua]) && out.size() < size_; --t)
                            addUnique(out, occ_.agentAt(goal, t));
                        if (out.size() >= 2)
                            return true;
                    }
                    out.clear();
                    crossingTabu_.clear();  // every delayed agent was tried: start again
                    return false;
                }

                void randomWalk(std::vector<int> &out)
                {
                    // The most delayed agent not picked lately (a tabu set, emptied once every agent was in it).
                    int a = -1;
                    for (std::size_t i = 0; i < paths_.size(); ++i)
                        if (tabu_.count(static_cast<int>(i)) == 0 &&
                            (a < 0 || delay(i) > delay(static_cast<std::size_t>(a))))
                            a = static_cast<int>(i);
                    if (a < 0 || delay(static_cast<std::size_t>(a)) == 0)
                    {
                        tabu_.clear();
                        a = static_cast<int>(draw(paths_.size()));
                    }
                    tabu_.insert(a);
                    out.push_back(a);
                    const auto ua = static_cast<std::size_t>(a);
                    const CellPath &p = paths_[ua];
                    const long cost = costOf(p);
                    for (int walk = 0; walk < walks_ && out.size() < size_; ++walk)
                    {
                        int t = static_cast<int>(draw(p.size()));
                        int c = p[static_cast<std::size_t>(t)];
                        // A walk that could still reach the goal earlier than the current path does.
                        while (t < cost && out.size() < size_)
                        {
                            const int degree = inst_.graph->degree(c);
                            const int k = uniformInt(rng_, 0, degree);
                            const int next = k == degree ? c : inst_.graph->neighbours(c)[k];
                            if (t + 1 + inst_.distance(ua, next) > cost)
                                break;
                            ++t;
                            c = next;
                            addUnique(out, occ_.agentAt(c, t));
                        }
                    }
                }

                std::vector<int> junctionsNear(int from) const
                {
                    std::vector<int> found = {from};
                    std::unordered_set<int> seen = {from};
                    std::vector<int> queue = {from};
                    for (std::size_t head = 0; head < queue.size() && found.size() < 4 * size_; ++head)
                        for (int k = 0; k < inst_.graph->degree(queue[head]); ++k)
                        {
                            const int v = inst_.graph->neighbours(queue[head])[k];
                            if (!seen.insert(v).second)
                                continue;
                            queue.push_back(v);
                            if (inst_.graph->degree(v) >= 3)
                                found.push_back(v);
                        }
                    return found;
                }

                void byCells(std::vector<int> &out, const std::vector<int> &cells)
                {
                    for (int c : cells)
                    {
                        std::vector<int> v = occ_.visitors(c);
                        std::sort(v.begin(), v.end());
                        v.erase(std::unique(v.begin(), v.end()), v.end());
                        shuffle(v, rng_);
                        for (int a : v)
                        {
                            if (out.size() >= size_)
                                return;
                            addUnique(out, a);
                        }
                    }
                }

                void region(std::vector<int> &out)
                {
                    const Cell centre = inst_.graph->cell(freeCells_[draw(freeCells_.size())]);
                    const int width = inst_.graph->width();
                    const int height = inst_.graph->cellCount() / width;
                    for (int r = 1; out.size() < size_ && r <= std::max(width, height); r *= 2)
                    {
                        std::vector<int> cells;
                        for (int y = std::max(0, centre.y - r); y <= std::min(height - 1, centre.y + r); ++y)
                            for (int x = std::max(0, centre.x - r); x <= std::min(width - 1, centre.x + r); ++x)
                                if (inst_.graph->free(y * width + x))
                                    cells.push_back(y * width + x);
                        byCells(out, cells);
                    }
                }

                const MapfInstance &inst_;
                const std::vector<CellPath> &paths_;
                const Occupancy &occ_;
                std::mt19937_64 &rng_;
                std::size_t size_;
                int walks_;
                std::vector<int> freeCells_;
                std::vector<int> junctions_;
                std::unordered_set<int> tabu_;
                std::unordered_set<int> crossingTabu_;
            };
        }  // namespace

        LNS::LNS(const ob::SpaceInformationPtr &si) : JointPlanner(si, "LNS")
        {
            specs_.optimizingPaths = true;
            declareParam<int>("init", this, &LNS::setInit, &LNS::getInit, "0:1:3");
            declareParam<int>("guide", this, &LNS::setGuide, &LNS::getGuide, "0:1:10");
            declareParam<double>("initw", this, &LNS::setInitW, &LNS::getInitW, "1.:0.1:10.");
            declareParam<int>("repairs", this, &LNS::setRepairs, &LNS::getRepairs, "0:1:100000000");
            declareParam<int>("neighbourhood", this, &LNS::setNeighbourhood, &LNS::getNeighbourhood, "2:1:128");
            declareParam<double>("reaction", this, &LNS::setReaction, &LNS::getReaction, "0.:0.01:1.");
            declareParam<int>("walks", this, &LNS::setWalks, &LNS::getWalks, "1:1:1000");
            declareParam<bool>("adaptive", this, &LNS::setAdaptive, &LNS::getAdaptive, "0,1");
            declareParam<bool>("anytime", this, &LNS::setAnytime, &LNS::getAnytime, "0,1");
            declareParam<int>("iterations", this, &LNS::setIterations, &LNS::getIterations, "0:1:100000000");
            declareParam<unsigned int>("seed", this, &LNS::setSeed, &LNS::getSeed, "0:1:4294967295");
            addAnytimeProgressProperties(bestSumOfCosts_, firstSolutionSeconds_, bestSolutionSeconds_);
            addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterationsDone_.load()); });
            addPlannerProgressProperty("initial collisions INTEGER",
                                       [this] { return std::to_string(initialCollisions_.load()); });
            addPlannerProgressProperty("collision repairs INTEGER",
                                       [this] { return std::to_string(collisionRepairs_.load()); });
            addPlannerProgressProperty("collision repair adopted time REAL",
                                       [this] { return std::to_string(repairAdoptedSeconds_.load()); });
        }

        void LNS::setInit(int v)
        {
            if (v < 0 || v > 3)
                throw ompl::Exception(getName(),
                                      "init must be 0 (LaCAM), 1 (PrioritizedPlanning), 2 (collision "
                                      "repair) or 3 (LaCAM, and collision repair on a second thread)");
            init_ = v;
        }

        void LNS::setGuide(int rounds)
        {
            if (rounds < 0 || rounds > 10)
                throw ompl::Exception(getName(), "guide must be in 0 .. 10");
            guide_ = rounds;
        }

        void LNS::setInitW(double w)
        {
            if (!(w >= 1.0 && w <= 10.0))
                throw ompl::Exception(getName(), "initw must be in [1, 10]");
            initW_ = w;
        }

        void LNS::setRepairs(int n)
        {
            if (n < 0)
                throw ompl::Exception(getName(), "repairs must be >= 0 (0: until the termination condition)");
            repairs_ = n;
        }

        void LNS::setNeighbourhood(int n)
        {
            if (n < 2 || n > 128)
                throw ompl::Exception(getName(), "neighbourhood must be in 2 .. 128");
            neighbourhood_ = n;
        }

        void LNS::setReaction(double r)
        {
            if (!(r >= 0.0 && r <= 1.0))
                throw ompl::Exception(getName(), "reaction must be in [0, 1]");
            reaction_ = r;
        }

        void LNS::setWalks(int n)
        {
            if (n < 1 || n > 1000)
                throw ompl::Exception(getName(), "walks must be in 1 .. 1000");
            walks_ = n;
        }

        void LNS::setIterations(int n)
        {
            if (n < 0)
                throw ompl::Exception(getName(), "iterations must be >= 0");
            iterations_ = n;
        }

        void LNS::resetRecords()
        {
            bestSumOfCosts_ = -1;
            firstSolutionSeconds_ = -1.0;
            bestSolutionSeconds_ = -1.0;
            iterationsDone_ = 0;
            initialCollisions_ = 0;
            collisionRepairs_ = 0;
            repairAdoptedSeconds_ = -1.0;
        }

        void LNS::clear()
        {
            JointPlanner::clear();
            resetRecords();
        }

        ob::PlannerStatus LNS::solve(const ob::PlannerTerminationCondition &ptc)
        {
            solveStart_ = std::chrono::steady_clock::now();
            resetRecords();
            return JointPlanner::solve(ptc);
        }

        JointSearchResult LNS::solveInstance(const MapfInstance &instance, const std::function<bool()> &stop)
        {
            auto elapsed = [this]
            { return std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart_).count(); };
            const std::size_t k = instance.agentCount();
            auto repair = [&, this](const std::function<bool()> &until)
            {
                CollisionRepairOptions options;
                options.neighbourhood = static_cast<std::size_t>(neighbourhood_);
                options.w = initW_;
                options.maxRepairs = repairs_;
                std::mt19937_64 initRng(mix64(seed_ ^ 0x4c4e5332ULL));
                CollisionRepairStats stats;
                JointSearchResult r = collisionRepair(instance, options, initRng, until, stats);
                lowLevelExpanded_ += stats.expanded;
                initialCollisions_ = stats.initialCollisions;
                collisionRepairs_ = stats.repairs;
                return r;
            };
            // init=3 with anytime on: the collision repair on a second thread, beside LaCAM and the LNS on this one;
            // its plan replaces the one being improved when it is cheaper. Only this thread polls the termination
            // condition (a counted work budget stays single-threaded); the other one stops when cancelled, which the
            // guard does on every way out.
            struct Beside
            {
                std::thread thread;
                std::atomic<bool> cancel{false};
                std::atomic<bool> done{false};
                JointSearchResult result;
                std::exception_ptr error;
                bool taken{false};
                void join()
                {
                    if (thread.joinable())
                        thread.join();
                    if (error)
                        std::rethrow_exception(std::exchange(error, nullptr));
                }
                ~Beside()
                {
                    cancel = true;
                    if (thread.joinable())
                        thread.join();
                }
            } beside;
            // Whether the repair's plan is there and costs less than \e soc.
            auto repairCheaper = [&](long soc)
            { return beside.result.outcome == JointSearchResult::Solved && sumOfCosts(beside.result.paths) < soc; };
            const bool concurrent = init_ == 3 && anytime_;
            if (concurrent)
                beside.thread = std::thread(
                    [&]
                    {
                        try
                        {
                            beside.result = repair([&] { return beside.cancel.load(); });
                        }
                        catch (...)
                        {
                            beside.error = std::current_exception();
                        }
                        beside.done = true;
                    });
            JointSearchResult result;
            // The initial plan.
            if (init_ == 0 || init_ == 3)
            {
                LacamSearch::Options options;
                options.anytime = false;
                options.seed = seed_;
                options.guideRounds = guide_;
                options.clockStart = solveStart_;
                std::atomic<long> nodes{0}, calls{0}, soc{-1};
                std::atomic<double> first{-1.0}, best{-1.0};
                LacamSearch search(instance, options, LacamCounters{nodes, calls, soc, first, best});
                result = search.run(stop);
            }
            else if (init_ == 2)
                result = repair(stop);
            else
            {
                std::vector<std::size_t> order(k);
                std::iota(order.begin(), order.end(), 0);
                PrioritizedPass pass = planInOrder(instance, order, true, -1, stop);
                lowLevelExpanded_ += pass.expanded;
                result.outcome = pass.outcome;
                result.paths = std::move(pass.paths);
                if (pass.outcome == JointSearchResult::Exhausted)
                    result.reason = "in the prioritized initial plan agent " + std::to_string(pass.failedAgent) +
                                    " finds no path around the agents before it";
            }
            if (init_ == 3 && (!concurrent || result.outcome != JointSearchResult::Solved))
            {
                // With anytime off the repair runs here, after LaCAM and before the iterations, so that the answer
                // does not depend on the machine's speed. Without LaCAM's plan (the time is up, or none exists) the
                // repair's is taken only if it is there already.
                if (concurrent)
                {
                    beside.cancel = true;
                    beside.join();
                }
                else if (result.outcome == JointSearchResult::Solved)
                    beside.result = repair(stop);
                beside.taken = true;
                if (repairCheaper(result.outcome == JointSearchResult::Solved ? sumOfCosts(result.paths)
                                                                              : std::numeric_limits<long>::max()))
                {
                    result = std::move(beside.result);
                    repairAdoptedSeconds_ = elapsed();
                }
            }
            if (result.outcome != JointSearchResult::Solved)
            {
                if (result.outcome == JointSearchResult::Exhausted && init_ != 0 && init_ != 3)
                {
                    // Only LaCAM's initial plan is complete: the other two give up without a proof.
                    result.gaveUp = true;  // both say why in result.reason
                }
                return result;
            }
            std::vector<CellPath> &paths = result.paths;
            long soc = sumOfCosts(paths);
            bestSumOfCosts_ = soc;
            firstSolutionSeconds_ = bestSolutionSeconds_ = elapsed();

            SafeIntervalTable table(instance.graph->cellCount());
            Occupancy occupancy(instance.graph->cellCount());
            for (std::size_t a = 0; a < k; ++a)
            {
                if ((a & 63) == 0 && stop())
                    return result;  // the initial plan, unimproved
                table.reserve(paths[a]);
                occupancy.add(static_cast<int>(a), paths[a]);
            }
            std::mt19937_64 rng(mix64(seed_ ^ 0x4c4e53ULL));
            Neighbourhoods neighbourhoods(instance, paths, occupancy, rng, static_cast<std::size_t>(neighbourhood_),
                                          walks_);
            double weights[HeuristicCount] = {1.0, 1.0, 1.0, 1.0};
            // Neighbourhood sizes: `neighbourhood` alone, or with `adaptive` 2, 4, 8, ... up to it, by roulette over
            // weights that follow the cost saved per agent replanned.
            std::vector<std::size_t> sizes;
            if (adaptive_)
                for (std::size_t n = 2; n < static_cast<std::size_t>(neighbourhood_); n *= 2)
                    sizes.push_back(n);
            sizes.push_back(static_cast<std::size_t>(neighbourhood_));
            std::vector<double> sizeWeights(sizes.size(), 1.0);
            // init=3: the repair's plan, once it is done, replaces the plan being improved when it is cheaper.
            auto adoptRepair = [&]
            {
                beside.join();
                beside.taken = true;
                if (!repairCheaper(soc))
                    return;
                for (std::size_t a = 0; a < k; ++a)
                {
                    table.release(paths[a]);
                    occupancy.remove(static_cast<int>(a), paths[a]);
                    paths[a] = std::move(beside.result.paths[a]);
                    table.reserve(paths[a]);
                    occupancy.add(static_cast<int>(a), paths[a]);
                }
                soc = sumOfCosts(paths);
                bestSumOfCosts_ = soc;
                bestSolutionSeconds_ = repairAdoptedSeconds_ = elapsed();
            };
            SippWorkspace workspace;
            for (long it = 0; anytime_ ? !stop() : it < iterations_; ++it)
            {
                if (!anytime_ && stop())
                    break;  // the best plan so far is still a plan
                if (concurrent && !beside.taken && beside.done)
                    adoptRepair();
                // Roulette over the adaptive weights.
                const double total = std::accumulate(std::begin(weights), std::end(weights), 0.0);
                double r = uniform(rng, 0.0, total);
                int h = 0;
                while (h < HeuristicCount - 1 && r >= weights[h])
                    r -= weights[h++];
                std::size_t z = 0;
                if (sizes.size() > 1)
                {
                    double rz = uniform(rng, 0.0, std::accumulate(sizeWeights.begin(), sizeWeights.end(), 0.0));
                    while (z + 1 < sizes.size() && rz >= sizeWeights[z])
                        rz -= sizeWeights[z++];
                }
                neighbourhoods.setSize(sizes[z]);
                bool ordered = false;
                const std::vector<int> group = neighbourhoods.pick(static_cast<Heuristic>(h), ordered);
                ++highLevelExpanded_;
                iterationsDone_ = it + 1;
                if (group.size() < 2)
                    continue;
                long oldCost = 0;
                for (int a : group)
                {
                    const auto ua = static_cast<std::size_t>(a);
                    oldCost += costOf(paths[ua]);
                    table.release(paths[ua]);
                }
                std::vector<int> order = group;
                if (!ordered)
                    shuffle(order, rng);
                std::vector<CellPath> fresh;
                long newCost = 0;
                long lowerRest = 0;  // BFS distances of the agents not replanned yet
                for (int a : group)
                    lowerRest +=
                        instance.distance(static_cast<std::size_t>(a), instance.starts[static_cast<std::size_t>(a)]);
                bool ok = true;
                for (int a : order)
                {
                    const auto ua = static_cast<std::size_t>(a);
                    lowerRest -= instance.distance(ua, instance.starts[ua]);
                    SippQuery q{instance.starts[ua], instance.goals[ua], &instance.distanceToGoal[ua], &table};
                    q.workspace = &workspace;
                    // Only a path that can still make the neighbourhood cheaper is of use.
                    q.costLimit = static_cast<int>(
                        std::min<long>(oldCost - 1 - newCost - lowerRest, std::numeric_limits<int>::max()));
                    SpaceTimeResult s = sipp(*instance.graph, q, stop);
                    lowLevelExpanded_ += s.expanded;
                    if (!s.found || s.stopped)
                    {
                        ok = false;
                        break;
                    }
                    newCost += costOf(s.path);
                    table.reserve(s.path);
                    fresh.push_back(std::move(s.path));
                    if (newCost >= oldCost)
                    {
                        ok = false;  // no better than before already
                        break;
                    }
                }
                const bool better = ok && newCost < oldCost;
                for (const CellPath &p : fresh)
                    table.release(p);
                if (better)
                    for (std::size_t i = 0; i < order.size(); ++i)
                    {
                        const auto ua = static_cast<std::size_t>(order[i]);
                        occupancy.remove(order[i], paths[ua]);
                        paths[ua] = std::move(fresh[i]);
                        occupancy.add(order[i], paths[ua]);
                    }
                for (int a : group)
                    table.reserve(paths[static_cast<std::size_t>(a)]);
                weights[h] =
                    reaction_ * static_cast<double>(better ? oldCost - newCost : 0) + (1.0 - reaction_) * weights[h];
                weights[h] = std::max(weights[h], 1e-3);  // every heuristic keeps a chance
                const double perAgent =
                    better ? static_cast<double>(oldCost - newCost) / static_cast<double>(group.size()) : 0.0;
                sizeWeights[z] = std::max(reaction_ * perAgent + (1.0 - reaction_) * sizeWeights[z], 1e-3);
                if (better)
                {
                    soc -= oldCost - newCost;
                    bestSumOfCosts_ = soc;
                    bestSolutionSeconds_ = elapsed();
                }
            }
            if (concurrent && !beside.taken)
            {
                beside.cancel = true;  // the time is up; a plan it finished just now is still taken
                adoptRepair();
            }
            return result;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(LNS, (fleet::planners::PlannerInfo{
                                "LNS",
                                "anytime: improves an initial plan (LaCAM, prioritized planning or collision "
                                "repair) by large neighbourhood search until the termination condition; "
                                "suboptimal, complete with init=0 and init=3 (LaCAM)",
                                fleet::planners::PlannerSpace::Joint, true,
                                [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                { return std::make_shared<fleet::planners::LNS>(si); }}));
