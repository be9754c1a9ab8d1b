/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/cbs/ConflictGraph.h"

#include <algorithm>
#include <map>
#include <set>

namespace fleet
{
    namespace planners
    {
        namespace
        {
            using Adjacency = std::vector<std::vector<int>>;

            // Smallest cover of the edges among vertices with alive[v], bounded by \e best (branch and bound).
            int coverBranch(const Adjacency &adj, std::vector<char> &alive, int used, int best)
            {
                int pick = -1;
                int pickDegree = 0;
                int edges = 0;
                for (std::size_t v = 0; v < adj.size(); ++v)
                {
                    if (!alive[v])
                        continue;
                    int d = 0;
                    for (int u : adj[v])
                        d += alive[static_cast<std::size_t>(u)] ? 1 : 0;
                    edges += d;
                    if (d > pickDegree)
                    {
                        pickDegree = d;
                        pick = static_cast<int>(v);
                    }
                }
                edges /= 2;
                if (pick < 0)
                    return used;
                // Lower bound: every vertex covers at most pickDegree edges.
                if (used + (edges + pickDegree - 1) / pickDegree >= best)
                    return best;
                // Branch 1: pick is in the cover.
                alive[static_cast<std::size_t>(pick)] = 0;
                best = std::min(best, coverBranch(adj, alive, used + 1, best));
                alive[static_cast<std::size_t>(pick)] = 1;
                // Branch 2: pick is not, so all its live neighbours are.
                std::vector<int> taken;
                for (int u : adj[static_cast<std::size_t>(pick)])
                    if (alive[static_cast<std::size_t>(u)])
                        taken.push_back(u);
                if (taken.size() > 1)
                {
                    for (int u : taken)
                        alive[static_cast<std::size_t>(u)] = 0;
                    best = std::min(best, coverBranch(adj, alive, used + static_cast<int>(taken.size()), best));
                    for (int u : taken)
                        alive[static_cast<std::size_t>(u)] = 1;
                }
                return best;
            }
        }  // namespace

        int minimumVertexCover(const std::vector<std::pair<int, int>> &edgeList, int exactLimit)
        {
            std::map<int, int> id;
            for (const auto &e : edgeList)
            {
                id.emplace(e.first, static_cast<int>(id.size()));
                id.emplace(e.second, static_cast<int>(id.size()));
            }
            const auto n = id.size();
            Adjacency adj(n);
            std::set<std::pair<int, int>> seen;
            for (const auto &e : edgeList)
            {
                int a = id[e.first], b = id[e.second];
                if (a == b)
                    continue;
                if (a > b)
                    std::swap(a, b);
                if (!seen.insert({a, b}).second)
                    continue;
                adj[static_cast<std::size_t>(a)].push_back(b);
                adj[static_cast<std::size_t>(b)].push_back(a);
            }
            // Connected components, each covered on its own.
            std::vector<int> comp(n, -1);
            int total = 0;
            for (std::size_t s = 0; s < n; ++s)
            {
                if (comp[s] >= 0)
                    continue;
                std::vector<int> members = {static_cast<int>(s)};
                comp[s] = static_cast<int>(s);
                for (std::size_t h = 0; h < members.size(); ++h)
                    for (int u : adj[static_cast<std::size_t>(members[h])])
                        if (comp[static_cast<std::size_t>(u)] < 0)
                        {
                            comp[static_cast<std::size_t>(u)] = static_cast<int>(s);
                            members.push_back(u);
                        }
                int edges = 0;
                for (int v : members)
                    edges += static_cast<int>(adj[static_cast<std::size_t>(v)].size());
                edges /= 2;
                if (edges == 0)
                    continue;
                std::vector<char> alive(n, 0);
                for (int v : members)
                    alive[static_cast<std::size_t>(v)] = 1;
                if (edges <= exactLimit)
                {
                    total += coverBranch(adj, alive, 0, static_cast<int>(members.size()));
                    continue;
                }
                int matching = 0;  // greedy maximal matching: a lower bound on the cover
                for (int v : members)
                {
                    if (!alive[static_cast<std::size_t>(v)])
                        continue;
                    for (int u : adj[static_cast<std::size_t>(v)])
                        if (alive[static_cast<std::size_t>(u)])
                        {
                            alive[static_cast<std::size_t>(u)] = 0;
                            alive[static_cast<std::size_t>(v)] = 0;
                            ++matching;
                            break;
                        }
                }
                total += matching;
            }
            return total;
        }
    }  // namespace planners
}  // namespace fleet
