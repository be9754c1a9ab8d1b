/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#include "planners/pmcbs/PmcbsSolver.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <tuple>

#include "core/Error.h"
#include "planners/pmcbs/RegionOccupancy.h"
#include "planners/pmcbs/RegionSipp.h"

namespace fleet
{
    namespace planners
    {
        namespace
        {
            using Plan = std::shared_ptr<const std::vector<RegionVisit>>;
            using Constraints = std::shared_ptr<const std::vector<RegionConstraint>>;

            /** A crowded fleet's high level restarts from a root with twice the start hold after this many
                expansions (chosen on the default warehouse: 8 made arrivals later where the first root converges
                within 32; one expansion per robot took more than 1 s for 200 robots). */
            constexpr std::size_t kPhaseExpansions = 32;
            /** Longest start hold of a crowded fleet's root, in dwells of the start region; that last phase runs until
                the time limit. */
            constexpr int kMaxStartHold = 16;

            /** A node of the constraint tree: constraints and region plans per robot (shared with the parent
                where unchanged, so a child costs one replanned robot). */
            struct CtNode
            {
                std::vector<Constraints> constraints;
                std::vector<Plan> plans;
                int cost{0};
                int conflicts{0};
                RegionConflict first;
                int id{0};
            };

            std::vector<std::vector<RegionVisit>> plainPlans(const CtNode &node)
            {
                std::vector<std::vector<RegionVisit>> out;
                out.reserve(node.plans.size());
                for (const auto &p : node.plans)
                    out.push_back(*p);
                return out;
            }

            /** The high level's bookkeeping: one solver run. */
            class Search
            {
            public:
                Search(const RegionGraph &graph, const std::vector<PmcbsRobot> &robots, const PmcbsOptions &options,
                       const std::function<bool()> &stop)
                    : graph_(graph), robots_(robots), options_(options), stop_(stop), sipp_(graph, options.margin)
                {
                    order_ = pmcbsPriorityOrder(robots);
                    rank_.assign(robots.size(), 0);
                    for (std::size_t i = 0; i < order_.size(); ++i)
                        rank_[static_cast<std::size_t>(order_[i])] = static_cast<int>(i);
                    started_ = std::chrono::steady_clock::now();
                }

                PmcbsResult run();

            private:
                bool outOfTime() const
                {
                    if (stop_ && stop_())
                        return true;
                    return options_.timeLimit > 0.0 &&
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
                               options_.timeLimit;
                }
                RegionSipp::Query query(int robot) const
                {
                    const PmcbsRobot &r = robots_[static_cast<std::size_t>(robot)];
                    RegionSipp::Query q;
                    q.startRegion = graph_.regionOf(r.start);
                    q.goalRegion = graph_.regionOf(r.goal);
                    q.earliestStart = std::max(r.earliestStart, options_.now);
                    q.presentFrom = options_.now;
                    q.service = r.service;
                    q.holdForever = options_.holdGoalForever;
                    return q;
                }
                /** Replans \e robot in \e node: keeps out of the robots in \e yieldTo, honours its constraints. */
                bool planRobot(int robot, const CtNode &node, const std::vector<int> &yieldTo,
                               std::vector<RegionVisit> &out, bool holdUnplannedStarts = false)
                {
                    RegionReservations reservations(graph_, options_.margin);
                    // Robots not planned yet are in their start regions at least until they could have left
                    // (startHold_ times the dwell).
                    if (holdUnplannedStarts)
                        for (std::size_t other = 0; other < robots_.size(); ++other)
                            if (static_cast<int>(other) != robot && !node.plans[other])
                            {
                                const RegionSipp::Query q = query(static_cast<int>(other));
                                reservations.addRobot(
                                    static_cast<int>(other),
                                    {{q.startRegion, q.presentFrom,
                                      q.earliestStart + startHold_ * sipp_.dwell(q.startRegion), true}});
                            }
                    for (const auto &c : *node.constraints[static_cast<std::size_t>(robot)])
                        reservations.addConstraint(c);
                    for (int other : yieldTo)
                        if (other != robot && node.plans[static_cast<std::size_t>(other)])
                            reservations.addRobot(other, *node.plans[static_cast<std::size_t>(other)]);
                    return sipp_.plan(query(robot), reservations, out, lowExpanded_);
                }
                /** Tries everyone, then the robots of higher priority, then nobody. */
                bool replan(int robot, const CtNode &node, std::vector<RegionVisit> &out)
                {
                    if (options_.avoidOthers)
                    {
                        std::vector<int> all, higher;
                        for (std::size_t i = 0; i < robots_.size(); ++i)
                        {
                            all.push_back(static_cast<int>(i));
                            if (rank_[i] < rank_[static_cast<std::size_t>(robot)])
                                higher.push_back(static_cast<int>(i));
                        }
                        if (planRobot(robot, node, all, out) || planRobot(robot, node, higher, out))
                            return true;
                    }
                    return planRobot(robot, node, {}, out);
                }
                void evaluate(CtNode &node) const
                {
                    node.cost = 0;
                    for (std::size_t i = 0; i < node.plans.size(); ++i)
                        node.cost += node.plans[i]->back().tIn - std::max(robots_[i].earliestStart, options_.now);
                    const auto conflicts = findRegionConflicts(graph_, plainPlans(node), options_.margin);
                    node.conflicts = static_cast<int>(conflicts.size());
                    if (!conflicts.empty())
                        node.first = conflicts.front();
                }
                std::vector<int> branchRobots(const CtNode &node) const;
                bool startsIn(const CtNode &node, int robot, int region, int t) const
                {
                    for (const auto &v : *node.plans[static_cast<std::size_t>(robot)])
                        if (v.region == region && v.tIn <= t && t < v.tOut + options_.margin)
                            return v.start;
                    return false;
                }
                /** How one run of the high level from a root ended. */
                enum class Phase
                {
                    Solved,
                    OutOfTime,
                    Exhausted,
                    OverBudget
                };
                /** Focal search of the constraint tree from \e root, at most \e budget expansions (0 = no bound). */
                Phase search(std::unique_ptr<CtNode> root, std::size_t budget, PmcbsResult &result);
                bool preCheck(PmcbsResult &result);
                /** Root (§III-D, prioritized): robots in priority order, each keeping out of those planned before it
                    (and of the start regions of those still to come) where it can; nullptr when a robot has no
                    region path at all (\e result says so). */
                std::unique_ptr<CtNode> buildRoot(PmcbsResult &result);
                /** The fleet fills the regions beyond the headroom of a fleet-sized graph. */
                bool crowded() const
                {
                    return graph_.capacitySum() <
                           graph_.options().capacityHeadroom * static_cast<double>(robots_.size());
                }
                /** Why a search may be slow. */
                std::string crowdingNote() const
                {
                    if (!crowded())
                        return "";
                    return " (" + std::to_string(robots_.size()) + " robots in regions holding " +
                           std::to_string(graph_.capacitySum()) +
                           ": a graph sized for the fleet, RegionGraphOptions::fleetSize, leaves more room)";
                }
                void finish(const CtNode &node, PmcbsResult &result) const;

                const RegionGraph &graph_;
                const std::vector<PmcbsRobot> &robots_;
                PmcbsOptions options_;
                std::function<bool()> stop_;
                RegionSipp sipp_;
                std::vector<int> order_, rank_;
                std::chrono::steady_clock::time_point started_;
                std::size_t lowExpanded_{0};
                /** Robots not planned yet hold their start region for this many dwells in the root. */
                int startHold_{1};
            };

            std::vector<int> Search::branchRobots(const CtNode &node) const
            {
                const RegionConflict &c = node.first;
                std::vector<std::pair<int, int>> keyed;  // (is a starter here, -rank): newcomers and low priority first
                int starters = 0;
                for (int r : c.robots)
                {
                    const bool s = startsIn(node, r, c.region, c.from);
                    starters += s;
                    keyed.push_back({s ? 1 : 0, -rank_[static_cast<std::size_t>(r)]});
                }
                std::vector<int> idx(c.robots.size());
                for (std::size_t i = 0; i < idx.size(); ++i)
                    idx[i] = static_cast<int>(i);
                std::sort(idx.begin(), idx.end(), [&](int a, int b) { return keyed[a] < keyed[b]; });
                const std::size_t take =
                    std::min(c.robots.size(),
                             static_cast<std::size_t>(std::max(graph_.region(c.region).capacity, starters) + 1));
                std::vector<int> out;
                for (std::size_t i = 0; i < take; ++i)
                    out.push_back(c.robots[static_cast<std::size_t>(idx[i])]);
                return out;
            }

            bool Search::preCheck(PmcbsResult &result)
            {
                std::set<std::pair<int, int>> starts;
                std::map<int, int> goalDemand;
                std::set<std::pair<int, int>> goals;
                // The checks that need no search first, then the capacity sum, then reachability (one Dijkstra per
                // goal region, polling the termination condition).
                for (std::size_t i = 0; i < robots_.size(); ++i)
                {
                    const auto &r = robots_[i];
                    const std::string who = "PMCBS robot " + std::to_string(i);
                    if (graph_.regionOf(r.start) < 0)
                        throw InputError(who, "start (" + std::to_string(r.start.x) + "," + std::to_string(r.start.y) +
                                                  ") is blocked or outside the grid");
                    if (graph_.regionOf(r.goal) < 0)
                        throw InputError(who, "goal (" + std::to_string(r.goal.x) + "," + std::to_string(r.goal.y) +
                                                  ") is blocked or outside the grid");
                    if (!starts.insert({r.start.x, r.start.y}).second)
                        throw InputError(who, "starts on the same cell as another robot");
                    if (r.service < 0)
                        throw InputError(who, "negative service time");
                    if (options_.holdGoalForever)
                    {
                        if (!goals.insert({r.goal.x, r.goal.y}).second)
                        {
                            result.status = PmcbsStatus::Unsolvable;
                            result.message = who + ": shares its goal cell with another robot";
                            return false;
                        }
                        const int g = graph_.regionOf(r.goal);
                        if (++goalDemand[g] > graph_.region(g).capacity)
                        {
                            result.status = PmcbsStatus::Unsolvable;
                            result.message = who + ": more robots would stay forever in region " + std::to_string(g) +
                                             " than its capacity";
                            return false;
                        }
                    }
                }
                const int capacity = graph_.capacitySum();
                if (static_cast<int>(robots_.size()) > capacity)
                {
                    result.status = PmcbsStatus::OverCapacity;
                    result.message = std::to_string(robots_.size()) + " robots exceed the capacity sum " +
                                     std::to_string(capacity) + " of the region graph (cells per robot " +
                                     std::to_string(graph_.options().cellsPerRobot) +
                                     "); size it for the fleet (RegionGraphOptions::fleetSize)";
                    return false;
                }
                for (std::size_t i = 0; i < robots_.size(); ++i)
                {
                    if (outOfTime())
                    {
                        result.status = PmcbsStatus::Timeout;
                        result.message = "time limit reached in the pre-check";
                        return false;
                    }
                    const auto &r = robots_[i];
                    if (sipp_.heuristic(graph_.regionOf(r.start), graph_.regionOf(r.goal)) >= kForever)
                    {
                        result.status = PmcbsStatus::Unsolvable;
                        result.message = "PMCBS robot " + std::to_string(i) + ": goal not reachable from its start";
                        return false;
                    }
                }
                return true;
            }

            void Search::finish(const CtNode &node, PmcbsResult &result) const
            {
                result.status = PmcbsStatus::Solved;
                result.plans.resize(robots_.size());
                result.entryOrder.assign(static_cast<std::size_t>(graph_.regionCount()), {});
                std::vector<std::tuple<int, int, int, int>> entries;  // region, tIn, rank, robot
                result.sumOfArrivals = 0;
                result.makespan = 0;
                for (std::size_t i = 0; i < robots_.size(); ++i)
                {
                    auto &p = result.plans[i];
                    p.regions = *node.plans[i];
                    p.cells = refineRegionPlan(graph_, p.regions, robots_[i].start, robots_[i].goal,
                                               std::max(robots_[i].earliestStart, options_.now));
                    p.arrival = p.cells.back().t;
                    result.sumOfArrivals += p.arrival - std::max(robots_[i].earliestStart, options_.now);
                    result.makespan = std::max(result.makespan, p.arrival);
                    for (const auto &v : p.regions)
                        entries.emplace_back(v.region, v.tIn, rank_[i], static_cast<int>(i));
                }
                std::sort(entries.begin(), entries.end());
                for (const auto &e : entries)
                    result.entryOrder[static_cast<std::size_t>(std::get<0>(e))].push_back(std::get<3>(e));
            }

            std::unique_ptr<CtNode> Search::buildRoot(PmcbsResult &result)
            {
                auto root = std::make_unique<CtNode>();
                const auto none = std::make_shared<const std::vector<RegionConstraint>>();
                root->constraints.assign(robots_.size(), none);
                root->plans.assign(robots_.size(), nullptr);
                auto rootOutOfTime = [&]
                {
                    if (!outOfTime())
                        return false;
                    result.status = PmcbsStatus::Timeout;
                    result.message = "time limit reached while building the root";
                    return true;
                };
                std::vector<int> planned;
                for (int robot : order_)
                {
                    if (rootOutOfTime())
                        return nullptr;
                    std::vector<RegionVisit> plan;
                    if (!(options_.avoidOthers && planRobot(robot, *root, planned, plan, true)) &&
                        !(options_.avoidOthers && planRobot(robot, *root, planned, plan)) &&
                        !planRobot(robot, *root, {}, plan))
                    {
                        result.status = PmcbsStatus::Unsolvable;
                        result.message = "PMCBS robot " + std::to_string(robot) + ": no region path to its goal";
                        return nullptr;
                    }
                    root->plans[static_cast<std::size_t>(robot)] =
                        std::make_shared<const std::vector<RegionVisit>>(plan);
                    planned.push_back(robot);
                }
                if (rootOutOfTime())
                    return nullptr;
                evaluate(*root);
                return root;
            }

            PmcbsResult Search::run()
            {
                PmcbsResult result;
                result.priorityOrder = order_;
                if (!preCheck(result))
                    return result;
                // A crowded fleet: robots planned late at the root find their start regions filled by those planned
                // before them and fall back to plans full of conflicts, which the constraint tree rarely resolves.
                // After kPhaseExpansions, restart from a root in which the robots still to come hold their start
                // regions twice as many dwells: later arrivals, far fewer conflicts.
                const std::size_t budget = crowded() ? kPhaseExpansions : 0;
                Phase phase = Phase::Exhausted;
                for (startHold_ = 1;; startHold_ *= 2)
                {
                    auto root = buildRoot(result);
                    if (!root)
                    {
                        result.lowLevelExpanded = lowExpanded_;
                        return result;
                    }
                    const bool last = budget == 0 || startHold_ >= kMaxStartHold;
                    phase = search(std::move(root), last ? 0 : budget, result);
                    if (phase == Phase::Solved || phase == Phase::OutOfTime || last)
                        break;
                }
                if (phase == Phase::OutOfTime)
                {
                    result.status = PmcbsStatus::Timeout;
                    result.message = "time limit reached" + crowdingNote();
                }
                else if (phase == Phase::Exhausted)
                {
                    result.status = PmcbsStatus::Exhausted;
                    result.message = "constraint tree exhausted";
                }
                result.lowLevelExpanded = lowExpanded_;
                return result;
            }

            Search::Phase Search::search(std::unique_ptr<CtNode> root, std::size_t budget, PmcbsResult &result)
            {
                std::vector<std::unique_ptr<CtNode>> nodes;
                nodes.push_back(std::move(root));
                std::set<std::pair<int, int>> open;         // (cost, id)
                std::set<std::tuple<int, int, int>> focal;  // (conflicts, cost, id)
                auto bound = [&](int minCost) { return options_.focalWeight * minCost; };
                auto push = [&](const CtNode &n, double currentBound)
                {
                    open.insert({n.cost, n.id});
                    if (n.cost <= currentBound)
                        focal.insert({n.conflicts, n.cost, n.id});
                };
                push(*nodes[0], bound(nodes[0]->cost));
                for (std::size_t expanded = 0; !focal.empty(); ++expanded)
                {
                    if (outOfTime())
                        return Phase::OutOfTime;
                    if (budget > 0 && expanded >= budget)
                        return Phase::OverBudget;
                    const int oldMin = open.begin()->first;
                    const auto top = *focal.begin();
                    focal.erase(focal.begin());
                    const CtNode &node = *nodes[static_cast<std::size_t>(std::get<2>(top))];
                    open.erase({node.cost, node.id});
                    ++result.highLevelExpanded;
                    if (node.conflicts == 0)
                    {
                        finish(node, result);
                        return Phase::Solved;
                    }
                    for (int robot : branchRobots(node))
                    {
                        auto child = std::make_unique<CtNode>(node);
                        child->id = static_cast<int>(nodes.size());
                        auto constraints = std::make_shared<std::vector<RegionConstraint>>(
                            *node.constraints[static_cast<std::size_t>(robot)]);
                        const int to = options_.intervalConstraints ? node.first.to : node.first.from + 1;
                        constraints->push_back({node.first.region, {node.first.from, to}});
                        child->constraints[static_cast<std::size_t>(robot)] = constraints;
                        std::vector<RegionVisit> plan;
                        if (!replan(robot, *child, plan))
                            continue;
                        child->plans[static_cast<std::size_t>(robot)] =
                            std::make_shared<const std::vector<RegionVisit>>(std::move(plan));
                        evaluate(*child);
                        const double b = bound(open.empty() ? child->cost : std::min(open.begin()->first, child->cost));
                        push(*child, b);
                        nodes.push_back(std::move(child));
                    }
                    // The lowest cost may have risen: admit the open nodes the wider bound now covers.
                    if (!open.empty() && open.begin()->first > oldMin)
                        for (auto it = open.begin(); it != open.end() && it->first <= bound(open.begin()->first); ++it)
                            focal.insert(
                                {nodes[static_cast<std::size_t>(it->second)]->conflicts, it->first, it->second});
                    if (focal.empty() && !open.empty())
                        for (auto it = open.begin(); it != open.end() && it->first <= bound(open.begin()->first); ++it)
                            focal.insert(
                                {nodes[static_cast<std::size_t>(it->second)]->conflicts, it->first, it->second});
                }
                return Phase::Exhausted;
            }
        }  // namespace

        const char *pmcbsStatusName(PmcbsStatus status)
        {
            switch (status)
            {
                case PmcbsStatus::Solved:
                    return "solved";
                case PmcbsStatus::Timeout:
                    return "timeout";
                case PmcbsStatus::Unsolvable:
                    return "unsolvable";
                case PmcbsStatus::Exhausted:
                    return "exhausted";
                case PmcbsStatus::OverCapacity:
                    return "over capacity";
            }
            return "?";
        }

        std::vector<int> pmcbsPriorityOrder(const std::vector<PmcbsRobot> &robots)
        {
            std::vector<int> order(robots.size());
            for (std::size_t i = 0; i < order.size(); ++i)
                order[i] = static_cast<int>(i);
            std::stable_sort(order.begin(), order.end(),
                             [&](int a, int b)
                             {
                                 const auto &ra = robots[static_cast<std::size_t>(a)],
                                            &rb = robots[static_cast<std::size_t>(b)];
                                 if (ra.deadline != rb.deadline)
                                     return ra.deadline < rb.deadline;
                                 return ra.utility > rb.utility;
                             });
            return order;
        }

        PmcbsResult solvePmcbs(const RegionGraph &graph, const std::vector<PmcbsRobot> &robots,
                               const PmcbsOptions &options, const std::function<bool()> &stop)
        {
            const auto t0 = std::chrono::steady_clock::now();
            Search search(graph, robots, options, stop);
            PmcbsResult result = search.run();
            result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return result;
        }
    }  // namespace planners
}  // namespace fleet
