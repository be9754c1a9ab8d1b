/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/ecbs/EcbsSearch.h"

#include <algorithm>
#include <queue>

#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        EcbsSearch::EcbsSearch(const MapfInstance &instance, double w, bool bypass,
                               std::atomic<long> &highLevelExpanded, std::atomic<long> &lowLevelExpanded)
            : instance_(instance)
            , w_(w)
            , bypass_(bypass)
            , highLevelExpanded_(highLevelExpanded)
            , lowLevelExpanded_(lowLevelExpanded)
            , table_(*instance.graph)
        {
        }

        EcbsSearch::~EcbsSearch() = default;

        const EcbsSearch::Path *EcbsSearch::plan(const Node &node, int agent, const std::function<bool()> &stop,
                                                 bool &stopped)
        {
            AgentConstraints constraints;
            for (const Node *n = &node; n != nullptr; n = n->parent)
                if (n->hasConstraint && n->added.agent == agent)
                {
                    if (n->added.type == PathConflict::Vertex)
                        constraints.addVertex(n->added.cell, n->added.t);
                    else
                        constraints.addEdge(n->added.cell, n->added.cell2, n->added.t);
                }
            const auto a = static_cast<std::size_t>(agent);
            SpaceTimeQuery q;
            q.start = instance_.starts[a];
            q.goal = instance_.goals[a];
            q.distances = &instance_.distanceToGoal[a];
            q.constraints = &constraints;
            q.avoid = &table_;
            q.workspace = &workspace_;
            SpaceTimeResult r = spaceTimeFocal(*instance_.graph, q, w_, stop);
            lowLevelExpanded_ += r.expanded;
            if (r.stopped)
                stopped = true;
            if (!r.found)
                return nullptr;
            paths_.push_back(std::make_unique<Path>());
            paths_.back()->cells = std::move(r.path);
            paths_.back()->lowerBound = r.lowerBound;
            return paths_.back().get();
        }

        EcbsSearch::Node *EcbsSearch::makeChild(Node &parent, const Constraint &c, const std::function<bool()> &stop,
                                                bool &stopped)
        {
            auto child = std::make_unique<Node>();
            child->parent = &parent;
            child->added = c;
            child->hasConstraint = true;
            child->paths = parent.paths;
            const auto x = static_cast<std::size_t>(c.agent);
            table_.remove(parent.paths[x]->cells);
            const Path *found = plan(*child, c.agent, stop, stopped);
            table_.add(parent.paths[x]->cells);
            if (found == nullptr)
                return nullptr;
            // The parent's bound for this agent stays valid under more constraints.
            const_cast<Path *>(found)->lowerBound = std::max(found->lowerBound, parent.paths[x]->lowerBound);
            child->paths[x] = found;
            child->cost = parent.cost - parent.paths[x]->cost() + found->cost();
            child->lb = parent.lb - parent.paths[x]->lowerBound + found->lowerBound;
            for (const PathConflict &pc : parent.conflicts)
                if (pc.a != c.agent && pc.b != c.agent)
                    child->conflicts.push_back(pc);
            for (int j = 0; j < static_cast<int>(child->paths.size()); ++j)
            {
                if (j == c.agent)
                    continue;
                const int lo = std::min(c.agent, j), hi = std::max(c.agent, j);
                appendConflicts(lo, child->paths[static_cast<std::size_t>(lo)]->cells, hi,
                                child->paths[static_cast<std::size_t>(hi)]->cells, child->conflicts, 1 << 30, window_);
            }
            child->id = static_cast<long>(nodes_.size());
            nodes_.push_back(std::move(child));
            return nodes_.back().get();
        }

        namespace
        {
            struct ByKey
            {
                long key;
                long second;
                long id;
                void *node;
                bool operator>(const ByKey &o) const
                {
                    if (key != o.key)
                        return key > o.key;
                    if (second != o.second)
                        return second > o.second;
                    return id > o.id;
                }
            };
            using Heap = std::priority_queue<ByKey, std::vector<ByKey>, std::greater<ByKey>>;
        }  // namespace

        JointSearchResult EcbsSearch::run(const std::function<bool()> &stop)
        {
            JointSearchResult result;
            const int k = static_cast<int>(instance_.agentCount());
            auto root = std::make_unique<Node>();
            root->paths.resize(static_cast<std::size_t>(k));
            bool stopped = false;
            for (int i = 0; i < k; ++i)
            {
                const Path *p = stop && stop() ? nullptr : plan(*root, i, stop, stopped);
                if (p == nullptr)
                {
                    stopped = stopped || (stop && stop());
                    for (int j = 0; j < i; ++j)
                        table_.remove(root->paths[static_cast<std::size_t>(j)]->cells);
                    result.outcome = stopped ? JointSearchResult::Stopped : JointSearchResult::Exhausted;
                    return result;
                }
                root->paths[static_cast<std::size_t>(i)] = p;
                root->cost += p->cost();
                root->lb += p->lowerBound;
                table_.add(p->cells);
            }
            for (int i = 0; i < k; ++i)
                table_.remove(root->paths[static_cast<std::size_t>(i)]->cells);
            for (int i = 0; i < k; ++i)
            {
                if (stop && stop())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                for (int j = i + 1; j < k; ++j)
                    appendConflicts(i, root->paths[static_cast<std::size_t>(i)]->cells, j,
                                    root->paths[static_cast<std::size_t>(j)]->cells, root->conflicts, 1 << 30, window_);
            }
            nodes_.push_back(std::move(root));

            Heap open;     // by LB: min LB is the bound's base
            Heap waiting;  // by cost: nodes not (yet) within the focal bound
            Heap focal;    // by number of conflicts, then cost
            double bound = -1.0;
            auto push = [&](Node *n)
            {
                open.push({n->lb, n->cost, n->id, n});
                if (n->cost <= bound)
                    focal.push(
                        {static_cast<long>(n->conflicts.size()), n->cost, -n->id, n});  // newest first among ties
                else
                    waiting.push({n->cost, static_cast<long>(n->conflicts.size()), n->id, n});
            };
            auto node = [](const ByKey &e) { return static_cast<Node *>(e.node); };
            push(nodes_.front().get());
            long lbMin = -1;
            while (true)
            {
                if (stop && stop())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                while (!open.empty() && node(open.top())->closed)
                    open.pop();
                if (open.empty())
                    break;
                if (open.top().key > lbMin)
                {
                    lbMin = open.top().key;
                    lowerBound_ = lbMin;
                    bound = w_ * static_cast<double>(lbMin) + 1e-9;
                    while (!waiting.empty() && waiting.top().key <= bound)
                    {
                        Node *n = node(waiting.top());
                        waiting.pop();
                        if (!n->closed)
                            focal.push({static_cast<long>(n->conflicts.size()), n->cost, -n->id,
                                        n});  // newest first among ties
                    }
                }
                while (!focal.empty() && node(focal.top())->closed)
                    focal.pop();
                if (focal.empty())
                    break;  // cannot happen: the min-LB node has cost <= w * LB
                Node &n = *node(focal.top());
                focal.pop();
                n.closed = true;
                if (n.conflicts.empty())
                {
                    for (const Path *p : n.paths)
                        result.paths.push_back(p->cells);
                    result.outcome = JointSearchResult::Solved;
                    return result;
                }
                ++highLevelExpanded_;
                const PathConflict c = *std::min_element(n.conflicts.begin(), n.conflicts.end(),
                                                         [](const PathConflict &x, const PathConflict &y)
                                                         { return std::tie(x.t, x.a, x.b) < std::tie(y.t, y.a, y.b); });
                const Constraint first{c.a, c.type, c.cell, c.cell2, c.t};
                const Constraint second{c.b, c.type, c.type == PathConflict::Vertex ? c.cell : c.cell2, c.cell, c.t};
                for (const Path *p : n.paths)
                    table_.add(p->cells);
                Node *children[2] = {makeChild(n, first, stop, stopped), nullptr};
                if (!stopped)
                    children[1] = makeChild(n, second, stop, stopped);
                for (const Path *p : n.paths)
                    table_.remove(p->cells);
                if (stopped)
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                // Bypass (as in EECBS, Li, Ruml, Koenig 2021): a child that is no costlier and has fewer conflicts
                // lends its path to the node instead of branching. The node keeps its own constraints, so the
                // adopted path keeps the node's lower bound for that agent.
                bool bypassed = false;
                for (Node *child : children)
                {
                    if (!bypass_ || bypassed || child == nullptr || child->cost > n.cost ||
                        child->conflicts.size() >= n.conflicts.size())
                        continue;
                    const auto x = static_cast<std::size_t>(child->added.agent);
                    paths_.push_back(std::make_unique<Path>(*child->paths[x]));
                    paths_.back()->lowerBound = n.paths[x]->lowerBound;
                    n.paths[x] = paths_.back().get();
                    n.cost = child->cost;
                    n.conflicts = child->conflicts;
                    n.id = static_cast<long>(nodes_.size()) + 1000000000L;  // fresh tie-break identity
                    child->closed = true;
                    bypassed = true;
                }
                if (bypassed)
                {
                    n.closed = false;
                    push(&n);
                    continue;
                }
                for (Node *child : children)
                    if (child != nullptr)
                        push(child);
            }
            result.outcome = JointSearchResult::Exhausted;
            return result;
        }
    }  // namespace planners
}  // namespace fleet
