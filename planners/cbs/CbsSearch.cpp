/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/cbs/CbsSearch.h"

#include <algorithm>
#include <cstdlib>
#include <queue>
#include <set>
#include <tuple>

#include "planners/cbs/ConflictGraph.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        CbsSearch::CbsSearch(const MapfInstance &instance, const CbsOptions &options,
                             std::atomic<long> &highLevelExpanded, std::atomic<long> &lowLevelExpanded)
            : instance_(instance)
            , options_(options)
            , highLevelExpanded_(highLevelExpanded)
            , lowLevelExpanded_(lowLevelExpanded)
            , table_(*instance.graph)
            , corridorDistances_(*instance.graph)
        {
        }

        CbsSearch::~CbsSearch() = default;

        AgentConstraints CbsSearch::constraintsFor(const Node &node, int agent) const
        {
            AgentConstraints out;
            for (const Node *n = &node; n != nullptr; n = n->parent)
                for (const Constraint &c : n->added)
                {
                    if (c.agent != agent)
                        continue;
                    switch (c.kind)
                    {
                        case Constraint::Vertex:
                            out.addVertex(c.cell, c.t);
                            break;
                        case Constraint::Edge:
                            out.addEdge(c.cell, c.cell2, c.t);
                            break;
                        case Constraint::ArrivalAfter:
                            out.requireArrivalAtLeast(c.t + 1);
                            break;
                        case Constraint::ArrivalBy:
                            out.requireArrivalAtMost(c.t);
                            break;
                        case Constraint::Barrier:
                            out.addBarrier(c.cell, c.t);
                            break;
                        case Constraint::Range:
                            for (int s = 0; s <= c.t; ++s)
                                out.addVertex(c.cell, s);
                            break;
                    }
                }
            return out;
        }

        CbsSearch::Path *CbsSearch::plan(const Node &, int agent, const AgentConstraints &constraints,
                                         const std::function<bool()> &stop, bool &stopped)
        {
            const auto a = static_cast<std::size_t>(agent);
            SpaceTimeQuery q;
            q.start = instance_.starts[a];
            q.goal = instance_.goals[a];
            q.distances = &instance_.distanceToGoal[a];
            q.constraints = &constraints;
            q.avoid = &table_;
            q.workspace = workspace_;
            q.boundByEarliestFinish = true;
            SpaceTimeResult r = spaceTimeAStar(*instance_.graph, q, stop);
            lowLevelExpanded_ += r.expanded;
            if (r.stopped)
                stopped = true;
            if (!r.found)
                return nullptr;
            paths_.push_back(std::make_unique<Path>());
            paths_.back()->cells = std::move(r.path);
            return paths_.back().get();
        }

        void CbsSearch::conflictsOf(const Node &node, int agent, std::vector<PathConflict> &out) const
        {
            for (int j = 0; j < static_cast<int>(node.paths.size()); ++j)
            {
                if (j == agent)
                    continue;
                const int lo = std::min(agent, j), hi = std::max(agent, j);
                appendConflicts(lo, node.paths[static_cast<std::size_t>(lo)]->cells, hi,
                                node.paths[static_cast<std::size_t>(hi)]->cells, out, 1 << 30, options_.window);
            }
        }

        const Mdd &CbsSearch::mddOf(const Node &node, int agent)
        {
            Path *p = node.paths[static_cast<std::size_t>(agent)];
            if (!p->mdd)
            {
                const auto a = static_cast<std::size_t>(agent);
                p->mdd = std::make_unique<Mdd>(*instance_.graph, instance_.starts[a], instance_.goals[a], p->cost(),
                                               instance_.distanceToGoal[a], constraintsFor(node, agent));
            }
            return *p->mdd;
        }

        void CbsSearch::evaluate(Node &node, const std::function<bool()> &stop)
        {
            if (node.evaluated)
                return;
            node.evaluated = true;
            if (!options_.prioritizeConflicts && !options_.conflictGraphHeuristic)
                return;
            node.cardinality.assign(node.conflicts.size(), NonCardinal);
            std::vector<std::pair<int, int>> cardinalEdges;
            auto cardinalFor = [&](int agent, const PathConflict &c, bool first)
            {
                const int cost = node.paths[static_cast<std::size_t>(agent)]->cost();
                if (c.type == PathConflict::Vertex)
                    return c.t >= cost || mddOf(node, agent).onlyCell(c.t, c.cell);
                const int from = first ? c.cell : c.cell2;
                const int to = first ? c.cell2 : c.cell;
                const Mdd &m = mddOf(node, agent);
                return m.onlyCell(c.t, from) && m.onlyCell(c.t + 1, to);
            };
            for (std::size_t k = 0; k < node.conflicts.size(); ++k)
            {
                if (stop && stop())
                    return;  // the caller sees the condition and stops
                const PathConflict &c = node.conflicts[k];
                const bool ca = cardinalFor(c.a, c, true);
                const bool cb = cardinalFor(c.b, c, false);
                node.cardinality[k] = ca && cb ? Cardinal : (ca || cb ? SemiCardinal : NonCardinal);
                if (ca && cb)
                    cardinalEdges.emplace_back(c.a, c.b);
            }
            if (options_.conflictGraphHeuristic && options_.weightedDependencyGraph)
            {
                node.h = std::max(node.h, weightedDependencyHeuristic(node, cardinalEdges, stop));
                return;
            }
            if (options_.conflictGraphHeuristic && options_.dependencyGraph)
            {
                std::set<std::pair<int, int>> joined(cardinalEdges.begin(), cardinalEdges.end());
                std::set<std::pair<int, int>> tried;
                for (const PathConflict &c : node.conflicts)
                {
                    const auto pair = std::make_pair(c.a, c.b);
                    if (joined.count(pair) == 0 && tried.insert(pair).second && dependent(node, c.a, c.b))
                        cardinalEdges.push_back(pair);
                }
            }
            if (options_.conflictGraphHeuristic)
                node.h = std::max(node.h, static_cast<long>(minimumVertexCover(cardinalEdges)));
        }

        long CbsSearch::weightedDependencyHeuristic(const Node &node, const std::vector<std::pair<int, int>> &cardinal,
                                                    const std::function<bool()> &stop)
        {
            const std::set<std::pair<int, int>> cardinalPairs(cardinal.begin(), cardinal.end());
            std::set<std::pair<int, int>> tried;
            std::vector<WeightedEdge> edges;
            for (const PathConflict &c : node.conflicts)
            {
                if (stop && stop())
                    break;  // a cover of fewer edges is still a lower bound
                const auto pair = std::make_pair(c.a, c.b);
                if (!tried.insert(pair).second || (cardinalPairs.count(pair) == 0 && !dependent(node, c.a, c.b)))
                    continue;
                // Both kinds of edge already prove an extra step, whatever the two-agent search had time to show.
                edges.push_back({c.a, c.b, std::max(1, pairWeight(node, c.a, c.b, stop))});
            }
            return minimumWeightedVertexCover(edges);
        }

        int CbsSearch::pairWeight(const Node &node, int a, int b, const std::function<bool()> &stop)
        {
            const Path *pa = node.paths[static_cast<std::size_t>(a)];
            const Path *pb = node.paths[static_cast<std::size_t>(b)];
            const auto key = std::make_pair(pa, pb);
            const auto hit = pairWeightCache_.find(key);
            if (hit != pairWeightCache_.end())
                return hit->second;
            // Enough for the aisle pairs of the warehouse maps (warehouse-10-20-10-2-1 even-10 K = 60: 455 nodes at
            // 256, 325 at 1,024, in the same time), while hard pairs on tiny maps stay cheap (0.9 s instead of 2.2 s).
            constexpr long kPairNodeLimit = 256;
            const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
            MapfInstance pair;
            pair.graph = instance_.graph;
            pair.starts = {instance_.starts[ua], instance_.starts[ub]};
            pair.goals = {instance_.goals[ua], instance_.goals[ub]};
            pair.distanceToGoal = {instance_.distanceToGoal[ua], instance_.distanceToGoal[ub]};
            CbsOptions options = options_;
            options.weightedDependencyGraph = false;
            std::atomic<long> pairExpanded{0};
            CbsSearch search(pair, options, pairExpanded, lowLevelExpanded_);
            search.workspace_ = workspace_;
            search.nodeLimit_ = kPairNodeLimit;
            for (const Node *n = &node; n != nullptr; n = n->parent)
                for (Constraint c : n->added)
                    if (c.agent == a || c.agent == b)
                    {
                        c.agent = c.agent == a ? 0 : 1;
                        search.rootConstraints_.push_back(c);
                    }
            search.run(stop);
            const int weight = static_cast<int>(std::max(0L, search.lowerBound_ - pa->cost() - pb->cost()));
            pairWeightCache_[key] = weight;
            return weight;
        }

        bool CbsSearch::dependent(const Node &node, int a, int b)
        {
            const Path *pa = node.paths[static_cast<std::size_t>(a)];
            const Path *pb = node.paths[static_cast<std::size_t>(b)];
            const auto key = std::make_pair(pa, pb);
            const auto hit = dependentCache_.find(key);
            if (hit != dependentCache_.end())
                return hit->second;
            const Mdd &ma = mddOf(node, a);
            const Mdd &mb = mddOf(node, b);
            const GridGraph &graph = *instance_.graph;
            const int horizon = std::max(ma.cost(), mb.cost());
            constexpr long kMaxJointStates = 20000;
            auto successors = [&](const Mdd &m, int u, int t, std::vector<int> &out)
            {
                out.clear();
                const std::vector<int> &next = m.level(t + 1);
                if (std::binary_search(next.begin(), next.end(), u))
                    out.push_back(u);
                for (int k = 0; k < graph.degree(u); ++k)
                    if (std::binary_search(next.begin(), next.end(), graph.neighbours(u)[k]))
                        out.push_back(graph.neighbours(u)[k]);
            };
            std::vector<std::pair<int, int>> layer = {
                {instance_.starts[static_cast<std::size_t>(a)], instance_.starts[static_cast<std::size_t>(b)]}};
            std::vector<int> sa, sb;
            long generated = 0;
            bool result = false;
            for (int t = 0; t < horizon && !layer.empty(); ++t)
            {
                std::vector<std::pair<int, int>> next;
                for (const auto &uv : layer)
                {
                    successors(ma, uv.first, t, sa);
                    successors(mb, uv.second, t, sb);
                    for (int va : sa)
                        for (int vb : sb)
                            if (va != vb && !(va == uv.second && vb == uv.first))
                                next.emplace_back(va, vb);
                }
                std::sort(next.begin(), next.end());
                next.erase(std::unique(next.begin(), next.end()), next.end());
                generated += static_cast<long>(next.size());
                if (generated > kMaxJointStates)
                {
                    layer = {{0, 0}};  // too big to decide: call them independent (keeps h admissible)
                    break;
                }
                layer.swap(next);
            }
            result = layer.empty();
            dependentCache_[key] = result;
            return result;
        }

        std::size_t CbsSearch::chooseConflict(const Node &node) const
        {
            std::size_t best = 0;
            auto key = [&](std::size_t k)
            {
                const PathConflict &c = node.conflicts[k];
                const int card = node.cardinality.empty() ? 0 : node.cardinality[k];
                return std::make_tuple(options_.prioritizeConflicts ? card : 0, c.t, c.a, c.b);
            };
            for (std::size_t k = 1; k < node.conflicts.size(); ++k)
                if (key(k) < key(best))
                    best = k;
            return best;
        }

        int CbsSearch::finishedAgent(const Node &node, const PathConflict &c) const
        {
            if (!options_.targetReasoning || c.type != PathConflict::Vertex)
                return -1;
            for (int agent : {c.a, c.b})
            {
                const auto i = static_cast<std::size_t>(agent);
                if (instance_.goals[i] == c.cell && c.t >= node.paths[i]->cost())
                    return agent;
            }
            return -1;
        }

        int CbsSearch::corridorBound(const Node &node, const CorridorStretch &stretch, int side, int agent, int other)
        {
            const int start = instance_.starts[static_cast<std::size_t>(agent)];
            const int otherStart = instance_.starts[static_cast<std::size_t>(other)];
            const int otherEnd = stretch.end[1 - side];
            // Before the other agent has crossed (it reaches its far end no earlier than it can under its
            // constraints), the agent can get to this end through the stretch no earlier than that plus the length.
            const int otherArrival =
                earliestArrival(*instance_.graph, otherStart, otherEnd, corridorDistances_.distances(otherEnd),
                                constraintsFor(node, other));
            if (otherArrival < 0)
                return -1;  // the other agent never gets there: no split needed on this stretch
            const int through = otherArrival + stretch.length();
            const int around = corridorDistances_.bypass(stretch.end[side], stretch.inner[side], start);
            return around < 0 ? through : std::min(through, around - 1);
        }

        bool CbsSearch::corridorSplit(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                                      std::vector<Constraint> &right)
        {
            const GridGraph &graph = *instance_.graph;
            Corridor corridor;
            if (!findCorridor(graph, graph.degree(c.cell) == 2 ? c.cell : c.cell2, corridor) ||
                corridor.position(c.cell) < 0 || corridor.position(c.cell2) < 0)
                return false;
            // Stretches between the corridor's ends and the two agents' goals on it, longest first.
            std::vector<int> cuts = {0, corridor.length()};
            for (int agent : {c.a, c.b})
            {
                const int p = corridor.position(instance_.goals[static_cast<std::size_t>(agent)]);
                if (p > 0 && p < corridor.length())
                    cuts.push_back(p);
            }
            std::sort(cuts.begin(), cuts.end());
            cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
            std::vector<std::pair<int, int>> stretches;
            for (std::size_t i = 0; i < cuts.size(); ++i)
                for (std::size_t j = i + 1; j < cuts.size(); ++j)
                    stretches.emplace_back(cuts[i], cuts[j]);
            std::stable_sort(stretches.begin(), stretches.end(),
                             [](const auto &x, const auto &y) { return x.second - x.first > y.second - y.first; });
            for (const auto &fromTo : stretches)
                if (stretchSplit(node, c, corridor, corridor.stretch(fromTo.first, fromTo.second), left, right))
                    return true;
            return false;
        }

        bool CbsSearch::stretchSplit(const Node &node, const PathConflict &c, const Corridor &corridor,
                                     const CorridorStretch &stretch, std::vector<Constraint> &left,
                                     std::vector<Constraint> &right)
        {
            // The current path of \e agent must stand on \e cell at some step <= bound, or its child would not change.
            auto visits = [&](int agent, int cell, int bound)
            {
                const CellPath &p = node.paths[static_cast<std::size_t>(agent)]->cells;
                for (int t = 0; t <= bound && t < static_cast<int>(p.size()); ++t)
                    if (p[static_cast<std::size_t>(t)] == cell)
                        return true;
                return false;
            };
            const int posA = corridor.position(instance_.starts[static_cast<std::size_t>(c.a)]);
            const int posB = corridor.position(instance_.starts[static_cast<std::size_t>(c.b)]);
            auto inside = [&](int p) { return p > stretch.from && p < stretch.to; };
            for (int side = 0; side < 2; ++side)
            {
                // With both agents starting inside, only b between a and a's end forces them to pass each other.
                if (inside(posA) && inside(posB) && (side == 1 ? posA > posB : posA < posB))
                    continue;
                const int boundA = corridorBound(node, stretch, side, c.a, c.b);
                const int boundB = corridorBound(node, stretch, 1 - side, c.b, c.a);
                if (visits(c.a, stretch.end[side], boundA) && visits(c.b, stretch.end[1 - side], boundB))
                {
                    left = {{c.a, Constraint::Range, stretch.end[side], stretch.end[side], boundA}};
                    right = {{c.b, Constraint::Range, stretch.end[1 - side], stretch.end[1 - side], boundB}};
                    return true;
                }
            }
            return false;
        }

        bool CbsSearch::rectangleSplit(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                                       std::vector<Constraint> &right) const
        {
            if (c.type != PathConflict::Vertex || c.t == 0)
                return false;
            const GridGraph &graph = *instance_.graph;
            const Cell z = graph.cell(c.cell);
            Cell start[2] = {graph.cell(instance_.starts[static_cast<std::size_t>(c.a)]),
                             graph.cell(instance_.starts[static_cast<std::size_t>(c.b)])};
            for (const Cell &s : start)
                if (std::abs(z.x - s.x) + std::abs(z.y - s.y) != c.t)
                    return false;  // not reached on a shortest path from the start
            // Reflect so that both agents move toward +x and +y.
            auto direction = [](int d0, int d1) { return d0 < 0 || d1 < 0 ? (d0 > 0 || d1 > 0 ? 0 : -1) : 1; };
            const int dx = direction(z.x - start[0].x, z.x - start[1].x);
            const int dy = direction(z.y - start[0].y, z.y - start[1].y);
            if (dx == 0 || dy == 0)
                return false;
            auto X = [dx](const Cell &p) { return dx * p.x; };
            auto Y = [dy](const Cell &p) { return dy * p.y; };
            // a1 starts further along x (and so, on the same anti-diagonal, lower in y) than a2.
            const bool aFirst = X(start[0]) > X(start[1]);
            const int agent[2] = {aFirst ? c.a : c.b, aFirst ? c.b : c.a};
            if (!aFirst)
                std::swap(start[0], start[1]);
            const int rsX = X(start[0]), rsY = Y(start[1]);
            // Each agent's monotone prefix: the steps it keeps moving toward +x or +y.
            std::vector<Cell> prefix[2];
            for (int i = 0; i < 2; ++i)
            {
                const CellPath &p = node.paths[static_cast<std::size_t>(agent[i])]->cells;
                prefix[i].push_back(graph.cell(p.front()));
                for (std::size_t t = 1; t < p.size(); ++t)
                {
                    const Cell q = graph.cell(p[t]);
                    const Cell &r = prefix[i].back();
                    if (X(q) + Y(q) != X(r) + Y(r) + 1 || X(q) < X(r) || Y(q) < Y(r))
                        break;
                    prefix[i].push_back(q);
                }
            }
            // Both current paths must reach their sides on time, or a child would keep its path.
            auto reaches = [&](int i, int xMax, int yMax)
            {
                for (const Cell &q : prefix[i])
                    if (i == 0 ? (Y(q) == yMax && X(q) <= xMax) : (X(q) == xMax && Y(q) <= yMax))
                        return true;
                return false;
            };
            int xr = X(prefix[1].back()), yt = Y(prefix[0].back());
            if (!(xr >= X(z) && yt >= Y(z) && reaches(0, xr, yt) && reaches(1, xr, yt)))
            {
                xr = X(z);  // the smallest rectangle, ending at the conflict, always qualifies
                yt = Y(z);
            }
            const int height = graph.cellCount() / graph.width();
            auto barrier = [&](int i, int fromX, int fromY, int toX, int toY, std::vector<Constraint> &out)
            {
                out.clear();
                for (int u = fromX; u <= toX; ++u)
                    for (int v = fromY; v <= toY; ++v)
                    {
                        const Cell q{dx * u, dy * v};
                        if (q.x < 0 || q.y < 0 || q.x >= graph.width() || q.y >= height || !graph.free(graph.index(q)))
                            continue;
                        const int t = std::abs(q.x - start[i].x) + std::abs(q.y - start[i].y);
                        out.push_back({agent[i], Constraint::Vertex, graph.index(q), graph.index(q), t});
                    }
            };
            barrier(0, rsX, yt, xr, yt, left);
            barrier(1, xr, rsY, xr, yt, right);
            return true;
        }

        std::pair<int, int> CbsSearch::split(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                                             std::vector<Constraint> &right)
        {
            const int finished = finishedAgent(node, c);
            if (finished >= 0)
            {
                // Target conflict: the other agent is on the finished agent's goal after its arrival. Either
                // that arrival comes later than t, or it stays and nobody else may be there from t on.
                const int other = finished == c.a ? c.b : c.a;
                left = {{finished, Constraint::ArrivalAfter, c.cell, c.cell, c.t}};
                right = {{finished, Constraint::ArrivalBy, c.cell, c.cell, c.t},
                         {other, Constraint::Barrier, c.cell, c.cell, c.t}};
                return {finished, other};
            }
            if (options_.corridorReasoning && corridorSplit(node, c, left, right))
                return {c.a, c.b};
            if (options_.rectangleReasoning && rectangleSplit(node, c, left, right))
                return {left.front().agent, right.front().agent};
            if (c.type == PathConflict::Vertex)
            {
                left = {{c.a, Constraint::Vertex, c.cell, c.cell, c.t}};
                right = {{c.b, Constraint::Vertex, c.cell, c.cell, c.t}};
            }
            else
            {
                left = {{c.a, Constraint::Edge, c.cell, c.cell2, c.t}};
                right = {{c.b, Constraint::Edge, c.cell2, c.cell, c.t}};
            }
            return {c.a, c.b};
        }

        CbsSearch::Node *CbsSearch::makeChild(Node &parent, std::vector<Constraint> added, int replan,
                                              const std::function<bool()> &stop, bool &stopped)
        {
            auto child = std::make_unique<Node>();
            child->parent = &parent;
            child->added = std::move(added);
            child->replanned = replan;
            child->paths = parent.paths;
            const Constraint c{replan, Constraint::Vertex, 0, 0, 0};
            const auto x = static_cast<std::size_t>(c.agent);
            const AgentConstraints constraints = constraintsFor(*child, c.agent);
            table_.remove(parent.paths[x]->cells);  // the table holds every parent path: drop the replanned one
            Path *path = plan(*child, c.agent, constraints, stop, stopped);
            table_.add(parent.paths[x]->cells);
            if (path == nullptr)
                return nullptr;
            child->paths[x] = path;
            child->g = parent.g - parent.paths[x]->cost() + path->cost();
            child->h = std::max(0L, parent.g + parent.h - child->g);  // pathmax: f never decreases
            for (const PathConflict &pc : parent.conflicts)
                if (pc.a != c.agent && pc.b != c.agent)
                    child->conflicts.push_back(pc);
            conflictsOf(*child, c.agent, child->conflicts);
            child->id = static_cast<long>(nodes_.size());
            nodes_.push_back(std::move(child));
            return nodes_.back().get();
        }

        namespace
        {
            struct OpenEntry
            {
                long f;
                std::size_t conflicts;
                long id;
                void *node;
                bool operator>(const OpenEntry &o) const
                {
                    if (f != o.f)
                        return f > o.f;
                    if (conflicts != o.conflicts)
                        return conflicts > o.conflicts;
                    return id > o.id;
                }
            };
        }  // namespace

        JointSearchResult CbsSearch::run(const std::function<bool()> &stop)
        {
            JointSearchResult result;
            const int k = static_cast<int>(instance_.agentCount());
            auto root = std::make_unique<Node>();
            root->added = rootConstraints_;
            root->paths.resize(static_cast<std::size_t>(k));
            bool stopped = false;
            for (int i = 0; i < k; ++i)
            {
                // Each agent avoids the ones planned before it, so the root starts with few conflicts.
                Path *p = stop && stop() ? nullptr : plan(*root, i, constraintsFor(*root, i), stop, stopped);
                if (p == nullptr)
                {
                    stopped = stopped || (stop && stop());
                    for (int j = 0; j < i; ++j)
                        table_.remove(root->paths[static_cast<std::size_t>(j)]->cells);
                    result.outcome = stopped ? JointSearchResult::Stopped : JointSearchResult::Exhausted;
                    return result;
                }
                root->paths[static_cast<std::size_t>(i)] = p;
                root->g += p->cost();
                table_.add(p->cells);
            }
            inTable_.assign(root->paths.begin(), root->paths.end());  // the table keeps the root's paths
            for (int i = 0; i < k; ++i)
            {
                if (stop && stop())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                for (int j = i + 1; j < k; ++j)
                    appendConflicts(i, root->paths[static_cast<std::size_t>(i)]->cells, j,
                                    root->paths[static_cast<std::size_t>(j)]->cells, root->conflicts, 1 << 30,
                                    options_.window);
            }
            nodes_.push_back(std::move(root));

            std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
            auto push = [&open](Node *n) { open.push({n->g + n->h, n->conflicts.size(), n->id, n}); };
            push(nodes_.front().get());
            long expanded = 0;
            while (!open.empty())
            {
                if (stop && stop())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                const OpenEntry top = open.top();
                open.pop();
                lowerBound_ = std::max(lowerBound_, top.f);
                Node &node = *static_cast<Node *>(top.node);
                if (node.conflicts.empty())
                {
                    lowerBound_ = node.g;
                    for (const Path *p : node.paths)
                        result.paths.push_back(p->cells);
                    result.outcome = JointSearchResult::Solved;
                    return result;
                }
                if (!node.evaluated)
                {
                    evaluate(node, stop);
                    if (stop && stop())
                    {
                        result.outcome = JointSearchResult::Stopped;
                        return result;
                    }
                    if (node.g + node.h > top.f)
                    {
                        push(&node);  // its f grew: let cheaper nodes go first
                        continue;
                    }
                }
                if (nodeLimit_ > 0 && expanded++ >= nodeLimit_)
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                ++highLevelExpanded_;
                const std::size_t ci = chooseConflict(node);
                const PathConflict c = node.conflicts[ci];
                const bool cardinal = !node.cardinality.empty() && node.cardinality[ci] == Cardinal;
                std::vector<Constraint> left, right;
                const std::pair<int, int> replan = split(node, c, left, right);
                table_.hold(inTable_, node.paths);
                Node *children[2] = {makeChild(node, left, replan.first, stop, stopped), nullptr};
                if (!stopped)
                    children[1] = makeChild(node, right, replan.second, stop, stopped);
                if (stopped)
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                bool bypassed = false;
                for (Node *child : children)
                {
                    if (!options_.bypass || cardinal || child == nullptr || bypassed)
                        continue;
                    if (child->g == node.g && child->conflicts.size() < node.conflicts.size())
                    {
                        const int x = child->replanned;
                        paths_.push_back(std::make_unique<Path>());
                        paths_.back()->cells = child->paths[static_cast<std::size_t>(x)]->cells;
                        node.paths[static_cast<std::size_t>(x)] = paths_.back().get();
                        node.conflicts = child->conflicts;
                        node.cardinality.clear();
                        node.evaluated = false;
                        bypassed = true;
                    }
                }
                if (bypassed)
                {
                    push(&node);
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
