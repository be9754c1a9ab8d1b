/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lns/CollisionRepair.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/Random.h"
#include "planners/search/ConflictTable.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipps.h"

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

            /** Calls \e visit(t) for each step t at which two paths collide: a shared cell at t (a path stays on its
                last cell), or a swap between t and t + 1. Stops, returning true, when \e visit returns true. */
            template <typename Visit>
            bool forEachCollision(const CellPath &a, const CellPath &b, Visit visit)
            {
                const std::size_t end = std::max(a.size(), b.size());
                for (std::size_t t = 0; t < end; ++t)
                {
                    const bool shared = at(a, t) == at(b, t);
                    const bool swap =
                        t + 1 < end && at(a, t) != at(a, t + 1) && at(a, t) == at(b, t + 1) && at(a, t + 1) == at(b, t);
                    if ((shared || swap) && visit(t))
                        return true;
                }
                return false;
            }

            /** Whether two paths collide. */
            bool collide(const CellPath &a, const CellPath &b)
            {
                return forEachCollision(a, b, [](std::size_t) { return true; });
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
                /** Plans \e a against the placed paths into paths_[a] (not placed): by SIPPS with them as soft
                    obstacles, the fewest collisions among paths of cost at most w times the shortest one, or more
                    when its goal is passed late; false when stopped. \e conflicts: the path's collisions with them,
                    counted by collisions(). */
                bool plan(int a, long &conflicts)
                {
                    const auto ua = static_cast<std::size_t>(a);
                    const int shortest = inst_.distance(ua, inst_.starts[ua]);
                    SippsQuery q{inst_.starts[ua], inst_.goals[ua], &inst_.distanceToGoal[ua], &reserved_};
                    q.workspace = &sippWorkspace_;
                    // At least until the goal is free for good, so that waiting for the last agent passing it is
                    // one of the answers.
                    const std::vector<SafeInterval> &atGoal = reserved_.intervals(inst_.goals[ua]);
                    const int freeForGood = atGoal.empty() ? 0 : atGoal.back().lo;
                    q.costLimit = std::max({shortest, static_cast<int>(options_.w * shortest), freeForGood + shortest});
                    SpaceTimeResult r = sipps(*inst_.graph, q, stop_);
                    stats_.expanded += r.expanded;
                    if (r.stopped)
                        return false;
                    if (!r.found)  // nothing is forbidden, and goals differ, so no other path holds this one
                        throw std::logic_error("collisionRepair: SIPPS found no path for agent " + std::to_string(a));
                    conflicts = collisions(r.path, table_);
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

                /** The agents on a cell at breadth-first distance d <= 6 of one of \e a's collisions, within d + 4
                    steps of it: by increasing d, up to four neighbourhoods' worth. */
                std::vector<int> nearCollisions(int a)
                {
                    const CellPath &p = paths_[static_cast<std::size_t>(a)];
                    std::vector<std::pair<int, int>> spots;  // (cell, step) of each collision
                    for (int b : partners(a))
                        forEachCollision(p, paths_[static_cast<std::size_t>(b)],
                                         [&](std::size_t t)
                                         {
                                             spots.emplace_back(at(p, t), static_cast<int>(t));
                                             return false;
                                         });
                    std::vector<int> out;
                    const std::size_t want = 4 * options_.neighbourhood;
                    for (const auto &[cell, step] : spots)
                    {
                        std::vector<int> frontier = {cell};
                        std::vector<int> seen = {cell};
                        for (int d = 0; !frontier.empty() && d <= 6 && out.size() < want; ++d)
                        {
                            std::vector<int> next;
                            for (int c : frontier)
                            {
                                for (int b : visitors_[static_cast<std::size_t>(c)])
                                {
                                    if (b == a || std::find(out.begin(), out.end(), b) != out.end())
                                        continue;
                                    const CellPath &q = paths_[static_cast<std::size_t>(b)];
                                    for (int t = std::max(0, step - d - 4); t <= step + d + 4; ++t)
                                        if (at(q, static_cast<std::size_t>(t)) == c)
                                        {
                                            out.push_back(b);
                                            break;
                                        }
                                }
                                for (int k = 0; k < inst_.graph->degree(c); ++k)
                                {
                                    const int v = inst_.graph->neighbours(c)[k];
                                    if (std::find(seen.begin(), seen.end(), v) == seen.end())
                                    {
                                        seen.push_back(v);
                                        next.push_back(v);
                                    }
                                }
                            }
                            frontier = std::move(next);
                        }
                    }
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
                    // The seed's part of the collision graph, breadth first (as MAPF-LNS2's collision-based
                    // neighbourhood); later, agents near its collisions, other colliding agents and agents whose paths
                    // cross the seed's: a collision may be unavoidable unless a third agent moves too (one that must
                    // wait for another to pass its goal, with nowhere to wait).
                    std::vector<int> group = {seed};
                    for (std::size_t i = 0; i < group.size() && group.size() < options_.neighbourhood; ++i)
                    {
                        std::vector<int> next = partners(group[i]);
                        shuffle(next, rng_);
                        for (int b : next)
                            if (group.size() < options_.neighbourhood)
                                addUnique(group, b);
                    }
                    // With few agents colliding (the last collisions, often at a goal another agent must pass), the
                    // agents near the seed's collisions in space and time come next: they hold the cells where it
                    // could wait or step aside.
                    if (colliding.size() <= options_.neighbourhood)
                        for (int b : nearCollisions(seed))
                            if (group.size() < options_.neighbourhood)
                                addUnique(group, b);
                    std::vector<int> crossing;
                    for (int c : paths_[static_cast<std::size_t>(seed)])
                        for (int b : visitors_[static_cast<std::size_t>(c)])
                            crossing.push_back(b);
                    std::sort(crossing.begin(), crossing.end());
                    crossing.erase(std::unique(crossing.begin(), crossing.end()), crossing.end());
                    shuffle(crossing, rng_);
                    std::vector<int> others = colliding;
                    shuffle(others, rng_);
                    const bool crossersFirst = uniformInt(rng_, 0, 1) == 1;
                    for (const std::vector<int> *pool :
                         {crossersFirst ? &crossing : &others, crossersFirst ? &others : &crossing})
                        for (int b : *pool)
                            if (group.size() < options_.neighbourhood)
                                addUnique(group, b);
                    // The group's collisions now, each counted once: against the rest, and within the group in
                    // the order below.
                    for (int a : group)
                        unplace(a);
                    long oldCollisions = 0;
                    std::vector<CellPath> old;
                    for (int a : group)
                    {
                        const CellPath &p = paths_[static_cast<std::size_t>(a)];
                        oldCollisions += collisions(p, table_);
                        old.push_back(p);
                        table_.add(p);
                    }
                    for (int a : group)
                        table_.remove(paths_[static_cast<std::size_t>(a)]);
                    std::vector<int> order = group;
                    shuffle(order, rng_);
                    long newCollisions = 0;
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
                        add(paths_[static_cast<std::size_t>(a)]);
                        planned.push_back(a);
                        if (newCollisions > oldCollisions)
                            break;  // cannot be kept
                    }
                    // Kept unless it has more collisions: equal counts are kept too, so that repairs move along a
                    // plateau (the same group replanned against the same paths often finds the same paths again).
                    const bool kept = !stopped && planned.size() == order.size() && newCollisions <= oldCollisions;
                    for (int a : planned)
                        remove(paths_[static_cast<std::size_t>(a)]);
                    if (!kept)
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
