/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/ecbs/EcbsSearch.h"

#include <algorithm>
#include <climits>
#include <queue>
#include <set>
#include <tuple>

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
            q.boundByEarliestFinish = true;
            q.countGoalVisitsAfterArrival = false;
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

        /** The high level's lists of open nodes: select() returns (and removes) the next node to expand, or
            nullptr when none is left; lowerBound() is the min LB over open nodes seen by the last select(). */
        class EcbsSearch::Lists
        {
        public:
            virtual ~Lists() = default;
            virtual void push(Node *n) = 0;
            virtual Node *select() = 0;
            /** Called after \e parent was expanded into \e children (nullptr: pruned), before they are pushed. */
            virtual void expanded(const Node &parent, Node *const children[2]) = 0;
            long lowerBound() const
            {
                return lbMin_;
            }

        protected:
            long lbMin_{-1};
        };

        /** Focal search: OPEN by LB, FOCAL (cost <= w * min LB) by conflicts; lazy deletion by Node::closed. */
        class EcbsSearch::FocalLists : public EcbsSearch::Lists
        {
        public:
            explicit FocalLists(double w) : w_(w)
            {
            }
            void push(Node *n) override
            {
                open_.push({n->lb, n->cost, n->id, n});
                if (n->cost <= bound_)
                    focal_.push({n->distance(), n->cost, -n->id, n});  // newest first among ties
                else
                    waiting_.push({n->cost, n->distance(), n->id, n});
            }
            Node *select() override
            {
                while (!open_.empty() && node(open_.top())->closed)
                    open_.pop();
                if (open_.empty())
                    return nullptr;
                if (open_.top().key > lbMin_)
                {
                    lbMin_ = open_.top().key;
                    bound_ = w_ * static_cast<double>(lbMin_) + 1e-9;
                    while (!waiting_.empty() && waiting_.top().key <= bound_)
                    {
                        Node *n = node(waiting_.top());
                        waiting_.pop();
                        if (!n->closed)
                            focal_.push({n->distance(), n->cost, -n->id, n});
                    }
                }
                while (!focal_.empty() && node(focal_.top())->closed)
                    focal_.pop();
                if (focal_.empty())
                    return nullptr;  // cannot happen: the min-LB node has cost <= w * LB
                Node *n = node(focal_.top());
                focal_.pop();
                n->closed = true;
                return n;
            }
            void expanded(const Node &, Node *const[2]) override
            {
            }

        private:
            static Node *node(const ByKey &e)
            {
                return static_cast<Node *>(e.node);
            }
            double w_;
            double bound_{-1.0};
            Heap open_;     // by LB: min LB is the bound's base
            Heap waiting_;  // by cost: nodes not (yet) within the focal bound
            Heap focal_;    // by number of conflicts, then cost
        };

        /** Explicit estimation search as in EECBS: CLEANUP by LB, OPEN by f^, FOCAL (f^ <= w * min f^) by the
            distance to go d (conflicts). A node is in all three lists (FOCAL when within its bound) from push to
            select, so the lists are ordered sets with exact removal. */
        class EcbsSearch::ExplicitEstimationLists : public EcbsSearch::Lists
        {
        public:
            explicit ExplicitEstimationLists(double w) : w_(w)
            {
            }
            void push(Node *n) override
            {
                n->costToGo = estimateCostToGo(*n);
                open_.insert(openKey(n));
                cleanup_.insert({n->lb, n->id, n});
                if (n->fHat() <= threshold_)
                    focal_.insert(focalKey(n));
            }
            Node *select() override
            {
                if (open_.empty())
                    return nullptr;
                updateFocal();
                lbMin_ = std::max(lbMin_, std::get<0>(*cleanup_.begin()));
                const double bound = w_ * static_cast<double>(lbMin_) + 1e-9;
                Node *n = std::get<3>(*focal_.begin());  // never empty: holds the OPEN top
                if (static_cast<double>(n->cost) > bound)
                {
                    n = std::get<3>(*open_.begin());
                    if (static_cast<double>(n->cost) > bound)
                        n = std::get<2>(*cleanup_.begin());
                }
                open_.erase(openKey(n));
                focal_.erase(focalKey(n));
                cleanup_.erase({n->lb, n->id, n});
                n->closed = true;
                return n;
            }
            void expanded(const Node &parent, Node *const children[2]) override
            {
                // One-step errors (Thayer and Ruml 2011) from the best child (least LB, then fewest conflicts):
                // the LB gained and the conflicts not removed by one expansion.
                const Node *best = nullptr;
                for (int i = 0; i < 2; ++i)
                    if (children[i] != nullptr &&
                        (best == nullptr || children[i]->lb < best->lb ||
                         (children[i]->lb == best->lb && children[i]->distance() < best->distance())))
                        best = children[i];
                if (best == nullptr)
                    return;
                sumCostError_ += static_cast<double>(best->lb - parent.lb);
                sumDistanceError_ += static_cast<double>(1 + best->distance() - parent.distance());
                ++errors_;
            }

        private:
            using OpenKey = std::tuple<long, long, long, Node *>;  // f^, d, id
            static OpenKey openKey(Node *n)
            {
                return {n->fHat(), n->distance(), n->id, n};
            }
            static OpenKey focalKey(Node *n)
            {
                return {n->distance(), n->fHat(), n->id, n};
            }
            /** c * d with c = mean cost error / (1 - mean distance error), the denominator kept >= 0.1 (each
                expansion is then taken to remove at least a tenth of a conflict); before any error is known, f^ =
                max(cost, LB). */
            long estimateCostToGo(const Node &n) const
            {
                if (errors_ == 0)
                    return std::max(0L, n.lb - n.cost);
                const double meanCost = sumCostError_ / static_cast<double>(errors_);
                const double meanDistance = sumDistanceError_ / static_cast<double>(errors_);
                const double c = meanCost / std::max(0.1, 1.0 - meanDistance);
                return static_cast<long>(c * static_cast<double>(n.distance()));
            }
            /** FOCAL holds the OPEN nodes with f^ <= threshold_; moves the threshold to w * min f^. */
            void updateFocal()
            {
                const long next = static_cast<long>(w_ * static_cast<double>(std::get<0>(*open_.begin())) + 1e-9);
                if (next > threshold_)
                {
                    for (auto it = open_.upper_bound({threshold_, LONG_MAX, LONG_MAX, nullptr});
                         it != open_.end() && std::get<0>(*it) <= next; ++it)
                        focal_.insert(focalKey(std::get<3>(*it)));
                }
                else if (next < threshold_)
                {
                    for (auto it = open_.upper_bound({next, LONG_MAX, LONG_MAX, nullptr});
                         it != open_.end() && std::get<0>(*it) <= threshold_; ++it)
                        focal_.erase(focalKey(std::get<3>(*it)));
                }
                threshold_ = next;
            }

            double w_;
            long threshold_{-1};
            std::set<OpenKey> open_;
            std::set<OpenKey> focal_;
            std::set<std::tuple<long, long, Node *>> cleanup_;  // LB, id
            double sumCostError_{0.0};
            double sumDistanceError_{0.0};
            long errors_{0};
        };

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
            inTable_ = root->paths;  // the table keeps the root's paths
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

            std::unique_ptr<Lists> lists;
            if (highLevel_ == EcbsHighLevel::Focal)
                lists = std::make_unique<FocalLists>(w_);
            else
                lists = std::make_unique<ExplicitEstimationLists>(w_);
            lists->push(nodes_.front().get());
            while (true)
            {
                if (stop && stop())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                Node *selected = lists->select();
                lowerBound_ = std::max(lowerBound_, lists->lowerBound());
                if (selected == nullptr)
                    break;
                Node &n = *selected;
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
                table_.hold(inTable_, n.paths);
                Node *children[2] = {makeChild(n, first, stop, stopped), nullptr};
                if (!stopped)
                    children[1] = makeChild(n, second, stop, stopped);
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
                    lists->push(&n);
                    continue;
                }
                lists->expanded(n, children);
                for (Node *child : children)
                    if (child != nullptr)
                        lists->push(child);
            }
            result.outcome = JointSearchResult::Exhausted;
            return result;
        }
    }  // namespace planners
}  // namespace fleet
