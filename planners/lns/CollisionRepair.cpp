/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lns/CollisionRepair.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/Random.h"
#include "planners/search/ConflictTable.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"
#include "planners/search/SpaceTimeSearch.h"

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

            int at(const CellPath &p, std::size_t t)
            {
                return p[std::min(t, p.size() - 1)];
            }

            /** Whether two paths collide: a shared cell at one step (a path stays on its last cell), or a swap. */
            bool collide(const CellPath &a, const CellPath &b)
            {
                const std::size_t end = std::max(a.size(), b.size());
                for (std::size_t t = 0; t < end; ++t)
                {
                    if (at(a, t) == at(b, t))
                        return true;
                    if (t + 1 < end && at(a, t) != at(a, t + 1) && at(a, t) == at(b, t + 1) && at(a, t + 1) == at(b, t))
                        return true;
                }
                return false;
            }

            /** Collisions of \e path with the paths in \e table (\e path itself not among them), counted as the
                focal low level counts them. */
            long collisions(const CellPath &path, const ConflictTable &table)
            {
                long n = 0;
                const int last = static_cast<int>(path.size()) - 1;
                for (int t = 0; t < last; ++t)
                    n += table.moveConflicts(path[static_cast<std::size_t>(t)], path[static_cast<std::size_t>(t) + 1],
                                             t);
                return n + table.visitsAfter(path.back(), last);
            }

            class Repair
            {
            public:
                Repair(const MapfInstance &inst, const CollisionRepairOptions &options, std::mt19937_64 &rng,
                       const std::function<bool()> &stop, CollisionRepairStats &stats)
                    : inst_(inst)
                    , options_(options)
                    , rng_(rng)
                    , stop_(stop)
                    , stats_(stats)
                    , table_(*inst.graph)
                    , reserved_(inst.graph->cellCount())
                    , visitors_(static_cast<std::size_t>(inst.graph->cellCount()))
                    , goalOwner_(static_cast<std::size_t>(inst.graph->cellCount()), -1)
                    , paths_(inst.agentCount())
                {
                    for (std::size_t a = 0; a < inst.agentCount(); ++a)
                        goalOwner_[static_cast<std::size_t>(inst.goals[a])] = static_cast<int>(a);
                }

                JointSearchResult run()
                {
                    JointSearchResult result;
                    result.outcome = JointSearchResult::Stopped;
                    std::vector<int> order(inst_.agentCount());
                    std::iota(order.begin(), order.end(), 0);
                    shuffle(order, rng_);
                    for (int a : order)
                    {
                        long c = 0;
                        if (!plan(a, c))
                            return result;
                        stats_.initialCollisions += c;
                        place(a);
                    }
                    while (true)
                    {
                        const std::vector<int> colliding = collidingAgents();
                        if (colliding.empty())
                            break;
                        if (stop_ && stop_())
                            return result;
                        if (options_.maxRepairs > 0 && stats_.repairs >= options_.maxRepairs)
                        {
                            result.outcome = JointSearchResult::Exhausted;
                            result.reason = std::to_string(stats_.repairs) + " collision repairs (repairs) left " +
                                            std::to_string(colliding.size()) + " agents colliding";
                            return result;
                        }
                        if (!repair(colliding))
                            return result;
                        ++stats_.repairs;
                    }
                    result.outcome = JointSearchResult::Solved;
                    result.paths = std::move(paths_);
                    return result;
                }

            private:
                /** Plans \e a against the placed paths into paths_[a] (not placed): by SIPP around them when a
                    path of cost at most w times the shortest one avoids them all, else by focal search with them as
                    soft constraints; false when stopped. */
                bool plan(int a, long &conflicts)
                {
                    const auto ua = static_cast<std::size_t>(a);
                    const int shortest = inst_.distance(ua, inst_.starts[ua]);
                    SippQuery hard{inst_.starts[ua], inst_.goals[ua], &inst_.distanceToGoal[ua], &reserved_};
                    hard.workspace = &sippWorkspace_;
                    hard.costLimit = static_cast<int>(options_.w * std::max(shortest, 1));
                    SpaceTimeResult r = sipp(*inst_.graph, hard, stop_);
                    stats_.expanded += r.expanded;
                    if (r.stopped)
                        return false;
                    if (!r.found)
                    {
                        // A long wait (for an agent that passes the goal late) may avoid them: no limit.
                        hard.costLimit = std::numeric_limits<int>::max();
                        r = sipp(*inst_.graph, hard, stop_);
                        stats_.expanded += r.expanded;
                        if (r.stopped)
                            return false;
                    }
                    if (r.found)
                    {
                        conflicts = 0;
                        paths_[ua] = std::move(r.path);
                        return true;
                    }
                    SpaceTimeQuery q;
                    q.start = inst_.starts[ua];
                    q.goal = inst_.goals[ua];
                    q.distances = &inst_.distanceToGoal[ua];
                    q.avoid = &table_;
                    q.workspace = &workspace_;
                    r = spaceTimeAStar(*inst_.graph, q, stop_);
                    stats_.expanded += r.expanded;
                    if (r.stopped || !r.found)
                        return false;  // not found cannot happen: nothing is forbidden and the goal is reachable
                    conflicts = r.conflicts;
                    paths_[ua] = std::move(r.path);
                    return true;
                }

                void add(const CellPath &p)
                {
                    table_.add(p);
                    reserved_.reserve(p);
                }
                void remove(const CellPath &p)
                {
                    table_.remove(p);
                    reserved_.release(p);
                }

                void place(int a)
                {
                    const CellPath &p = paths_[static_cast<std::size_t>(a)];
                    add(p);
                    for (int c : p)
                        visitors_[static_cast<std::size_t>(c)].push_back(a);
                }

                void unplace(int a)
                {
                    const CellPath &p = paths_[static_cast<std::size_t>(a)];
                    remove(p);
                    for (int c : p)
                    {
                        auto &v = visitors_[static_cast<std::size_t>(c)];
                        const auto it = std::find(v.begin(), v.end(), a);
                        *it = v.back();
                        v.pop_back();
                    }
                }

                std::vector<int> collidingAgents()
                {
                    std::vector<int> out;
                    for (std::size_t a = 0; a < paths_.size(); ++a)
                    {
                        // Every step of the agent's own path counts once in the table (its cell, or its goal).
                        const long own = costOf(paths_[a]);
                        if (collisions(paths_[a], table_) - own > 0)
                            out.push_back(static_cast<int>(a));
                    }
                    return out;
                }

                /** The agents whose paths collide with \e a's. */
                std::vector<int> partners(int a)
                {
                    const CellPath &p = paths_[static_cast<std::size_t>(a)];
                    std::vector<int> candidates;
                    for (int c : p)
                    {
                        const auto &v = visitors_[static_cast<std::size_t>(c)];
                        candidates.insert(candidates.end(), v.begin(), v.end());
                        if (goalOwner_[static_cast<std::size_t>(c)] >= 0)
                            candidates.push_back(goalOwner_[static_cast<std::size_t>(c)]);
                    }
                    std::sort(candidates.begin(), candidates.end());
                    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
                    std::vector<int> out;
                    for (int b : candidates)
                        if (b != a && collide(p, paths_[static_cast<std::size_t>(b)]))
                            out.push_back(b);
                    return out;
                }

                static void addUnique(std::vector<int> &group, int a)
                {
                    if (std::find(group.begin(), group.end(), a) == group.end())
                        group.push_back(a);
                }

                /** One collision-repair step; false when stopped. */
                bool repair(const std::vector<int> &colliding)
                {
                    const int seed = colliding[static_cast<std::size_t>(
                        uniformInt(rng_, 0, static_cast<int>(colliding.size()) - 1))];
                    std::vector<int> group = {seed};
                    std::vector<int> near = partners(seed);
                    shuffle(near, rng_);
                    std::vector<int> others = colliding;
                    shuffle(others, rng_);
                    for (const std::vector<int> *pool : {&near, &others})
                        for (int b : *pool)
                            if (group.size() < options_.neighbourhood)
                                addUnique(group, b);
                    // The group's collisions now, each counted once: against the rest, and within the group in
                    // the order below.
                    for (int a : group)
                        unplace(a);
                    long oldCollisions = 0, oldCost = 0;
                    std::vector<CellPath> old;
                    for (int a : group)
                    {
                        const CellPath &p = paths_[static_cast<std::size_t>(a)];
                        oldCollisions += collisions(p, table_);
                        oldCost += costOf(p);
                        old.push_back(p);
                        table_.add(p);
                    }
                    for (int a : group)
                        table_.remove(paths_[static_cast<std::size_t>(a)]);
                    std::vector<int> order = group;
                    shuffle(order, rng_);
                    long newCollisions = 0, newCost = 0;
                    std::vector<int> planned;
                    bool stopped = false;
                    for (int a : order)
                    {
                        long c = 0;
                        if (!plan(a, c))
                        {
                            stopped = true;
                            break;
                        }
                        newCollisions += c;
                        newCost += costOf(paths_[static_cast<std::size_t>(a)]);
                        add(paths_[static_cast<std::size_t>(a)]);
                        planned.push_back(a);
                        if (newCollisions > oldCollisions)
                            break;  // cannot be better
                    }
                    const bool better =
                        !stopped && planned.size() == order.size() &&
                        (newCollisions < oldCollisions || (newCollisions == oldCollisions && newCost < oldCost));
                    for (int a : planned)
                        remove(paths_[static_cast<std::size_t>(a)]);
                    if (!better)
                        for (std::size_t i = 0; i < group.size(); ++i)
                            paths_[static_cast<std::size_t>(group[i])] = std::move(old[i]);
                    for (int a : group)
                        place(a);
                    return !stopped;
                }

                const MapfInstance &inst_;
                const CollisionRepairOptions &options_;
                std::mt19937_64 &rng_;
                const std::function<bool()> &stop_;
                CollisionRepairStats &stats_;
                ConflictTable table_;
                SafeIntervalTable reserved_;  // the same paths, for the SIPP low level
                SpaceTimeWorkspace workspace_;
                SippWorkspace sippWorkspace_;
                std::vector<std::vector<int>> visitors_;  // per cell: the agents on it, once per step
                std::vector<int> goalOwner_;
                std::vector<CellPath> paths_;
            };
        }  // namespace

        JointSearchResult collisionRepair(const MapfInstance &instance, const CollisionRepairOptions &options,
                                          std::mt19937_64 &rng, const std::function<bool()> &stop,
                                          CollisionRepairStats &stats)
        {
            Repair repair(instance, options, rng, stop, stats);
            return repair.run();
        }
    }  // namespace planners
}  // namespace fleet
