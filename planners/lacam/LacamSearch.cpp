/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lacam/LacamSearch.h"

#include <algorithm>
#include <array>
#include <queue>
#include <utility>

namespace fleet
{
    namespace planners
    {
        /** A low-level node: agent \e agent at \e cell in the successor, plus every constraint up the chain. */
        struct LacamSearch::Constraint
        {
            const Constraint *parent;
            int agent;
            int cell;
            int depth;  ///< how many agents the chain fixes (the first \e depth of the node's order)
        };

        /** A high-level node: one configuration, stored once. */
        struct LacamSearch::Node
        {
            std::vector<int> config;
            std::vector<std::uint16_t> waiting;  ///< steps since each agent was last on its goal (PIBT priority)
            std::size_t hash{0};
            long id{0};
            Node *parent{nullptr};
            long g{0};
            long h{0};
            long f{0};
            std::vector<std::pair<Node *, long>> neighbours;  ///< successors found so far, with the edge cost
            std::vector<const Constraint *> tree;             ///< the constraint queue, consumed from treeHead
            std::size_t treeHead{0};
        };

        std::size_t LacamSearch::NodeHash::operator()(const Node *n) const
        {
            return n->hash;
        }

        bool LacamSearch::NodeEqual::operator()(const Node *a, const Node *b) const
        {
            return a->config == b->config;
        }

        namespace
        {
            std::size_t hashConfig(const std::vector<int> &config)
            {
                std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ config.size();
                for (int c : config)
                {
                    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c)) + 0x9e3779b97f4a7c15ULL + (h << 6) +
                         (h >> 2);
                }
                h ^= h >> 31;
                h *= 0xbf58476d1ce4e5b9ULL;
                h ^= h >> 29;
                return static_cast<std::size_t>(h);
            }

            /** Fisher-Yates with the generator's raw output, so the order depends on the seed alone. */
            template <typename T, std::size_t N>
            void shuffle(std::array<T, N> &items, int count, SplitMix64 &rng)
            {
                for (int k = count - 1; k > 0; --k)
                    std::swap(items[static_cast<std::size_t>(k)],
                              items[static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(k + 1))]);
            }
        }  // namespace

        LacamSearch::LacamSearch(const MapfInstance &instance, const Options &options, LacamCounters counters)
            : instance_(instance)
            , options_(options)
            , counters_(counters)
            , pibt_(instance, options.swap, options.dodge)
            , rng_(options.seed)
        {
            const std::size_t n = instance.agentCount();
            rankAgent_.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                rankAgent_[i] = static_cast<int>(i);
            std::stable_sort(rankAgent_.begin(), rankAgent_.end(),
                             [&](int a, int b)
                             {
                                 return instance.distance(static_cast<std::size_t>(a),
                                                          instance.starts[static_cast<std::size_t>(a)]) >
                                        instance.distance(static_cast<std::size_t>(b),
                                                          instance.starts[static_cast<std::size_t>(b)]);
                             });
            agentRank_.resize(n);
            for (std::size_t r = 0; r < n; ++r)
                agentRank_[static_cast<std::size_t>(rankAgent_[r])] = static_cast<int>(r);
            constraints_.push_back({nullptr, -1, -1, 0});
        }

        LacamSearch::~LacamSearch() = default;

        double LacamSearch::elapsed() const
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - options_.clockStart).count();
        }

        long LacamSearch::edgeCost(const std::vector<int> &from, const std::vector<int> &to) const
        {
            long cost = 0;
            for (std::size_t i = 0; i < from.size(); ++i)
                if (from[i] != instance_.goals[i] || to[i] != instance_.goals[i])
                    ++cost;
            return cost;
        }

        long LacamSearch::heuristic(const std::vector<int> &config) const
        {
            long h = 0;
            for (std::size_t i = 0; i < config.size(); ++i)
                h += instance_.distance(i, config[i]);
            return h;
        }

        LacamSearch::Node *LacamSearch::makeNode(std::vector<int> &config, Node *parent, bool &known)
        {
            Node probe;
            probe.hash = hashConfig(config);
            probe.config.swap(config);
            const auto it = explored_.find(&probe);
            if (it != explored_.end())
            {
                probe.config.swap(config);
                known = true;
                return *it;
            }
            known = false;
            nodes_.emplace_back();
            Node &node = nodes_.back();
            node.config.swap(probe.config);
            node.hash = probe.hash;
            node.id = static_cast<long>(nodes_.size()) - 1;
            node.parent = parent;
            node.h = heuristic(node.config);
            const std::size_t n = node.config.size();
            node.waiting.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const bool atGoal = node.config[i] == instance_.goals[i];
                const int before = parent ? parent->waiting[i] : 0;
                node.waiting[i] = atGoal ? 0 : static_cast<std::uint16_t>(std::min(before + 1, 65535));
            }
            node.g = parent ? parent->g + edgeCost(parent->config, node.config) : 0;
            node.f = node.g + node.h;
            node.tree.push_back(&constraints_.front());
            explored_.insert(&node);
            counters_.highLevelNodes = static_cast<long>(nodes_.size());
            return &node;
        }

        void LacamSearch::computeOrder(const Node &node)
        {
            const std::size_t n = node.config.size();
            keys_.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                keys_[i] = (static_cast<std::uint64_t>(65535 - node.waiting[i]) << 32) |
                           static_cast<std::uint32_t>(agentRank_[i]);
            std::sort(keys_.begin(), keys_.end());
            order_.resize(n);
            for (std::size_t k = 0; k < n; ++k)
                order_[k] = rankAgent_[static_cast<std::size_t>(keys_[k] & 0xffffffffULL)];
        }

        bool LacamSearch::relax(Node *from, const std::function<bool()> &stop)
        {
            using Entry = std::pair<long, long>;  // (g, node id): ties in id order, so runs repeat exactly
            std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
            queue.push({from->g, from->id});
            long popped = 0;
            while (!queue.empty())
            {
                if ((++popped & 255) == 0 && stop())
                    return false;
                const Entry top = queue.top();
                queue.pop();
                Node &node = nodes_[static_cast<std::size_t>(top.second)];
                if (top.first > node.g)
                    continue;
                for (const auto &edge : node.neighbours)
                {
                    const long g = node.g + edge.second;
                    if (g < edge.first->g)
                    {
                        edge.first->g = g;
                        edge.first->f = g + edge.first->h;
                        edge.first->parent = &node;
                        queue.push({g, edge.first->id});
                    }
                }
            }
            return true;
        }

        void LacamSearch::considerGoal(const Node *goal)
        {
            std::vector<const Node *> chain;
            for (const Node *n = goal; n != nullptr; n = n->parent)
                chain.push_back(n);
            std::reverse(chain.begin(), chain.end());
            const std::size_t n = instance_.agentCount();
            long soc = 0;
            std::vector<std::size_t> arrival(n, 0);  // last step at which the agent was off its goal, plus one
            for (std::size_t t = chain.size(); t-- > 0;)
            {
                for (std::size_t i = 0; i < n; ++i)
                    if (arrival[i] == 0 && chain[t]->config[i] != instance_.goals[i])
                        arrival[i] = t + 1;
            }
            for (std::size_t i = 0; i < n; ++i)
                soc += static_cast<long>(arrival[i]);
            if (bestSoc_ >= 0 && soc >= bestSoc_)
                return;
            bestSoc_ = soc;
            bestPaths_.assign(n, {});
            for (std::size_t i = 0; i < n; ++i)
            {
                bestPaths_[i].reserve(arrival[i] + 1);
                for (std::size_t t = 0; t <= arrival[i]; ++t)
                    bestPaths_[i].push_back(chain[t]->config[i]);
            }
            const double seconds = elapsed();
            if (improvements_.empty())
                counters_.firstSolutionSeconds = seconds;
            improvements_.push_back({seconds, soc});
            counters_.bestSumOfCosts = soc;
            counters_.bestSolutionSeconds = seconds;
        }

        JointSearchResult LacamSearch::run(const std::function<bool()> &stop)
        {
            JointSearchResult result;
            if (stop())
            {
                result.outcome = JointSearchResult::Stopped;
                return result;
            }
            if (options_.guideRounds > 0)
            {
                SplitMix64 guideRng(options_.seed ^ 0x6775696465ULL);
                guides_ = std::make_unique<Guides>(instance_, options_.guideRounds, guideRng, stop);
                if (guides_->stopped())
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                pibt_.setGuides(guides_.get());
            }
            const std::size_t n = instance_.agentCount();
            std::vector<int> next = instance_.starts;
            bool known = false;
            std::vector<Node *> open = {makeNode(next, nullptr, known)};
            bool stopped = false;
            while (!open.empty())
            {
                if (stop())
                {
                    stopped = true;
                    break;
                }
                if (goal_ != nullptr && options_.restartProbability > 0.0 &&
                    static_cast<double>(rng_() >> 11) * 0x1.0p-53 < options_.restartProbability)
                    open.push_back(&nodes_.front());  // re-enter at the start configuration
                Node *node = open.back();
                if (goal_ == nullptr && node->h == 0)
                {
                    goal_ = node;
                    considerGoal(node);
                    if (!options_.anytime)
                        break;
                }
                if (goal_ != nullptr && node->f >= goal_->g)
                {
                    open.pop_back();
                    continue;
                }
                if (node->treeHead == node->tree.size())
                {
                    std::vector<const Constraint *>().swap(node->tree);
                    node->treeHead = 0;
                    open.pop_back();
                    continue;
                }
                const Constraint *constraint = node->tree[node->treeHead++];
                computeOrder(*node);
                if (constraint->depth < static_cast<int>(n))
                {
                    // Low-level expansion: the next agent in the order at each of its cells, in random order.
                    const int agent = order_[static_cast<std::size_t>(constraint->depth)];
                    const int here = node->config[static_cast<std::size_t>(agent)];
                    const GridGraph &graph = *instance_.graph;
                    std::array<int, 5> cells{};
                    int count = 0;
                    cells[static_cast<std::size_t>(count++)] = here;
                    for (int k = 0; k < graph.degree(here); ++k)
                        cells[static_cast<std::size_t>(count++)] = graph.neighbours(here)[k];
                    shuffle(cells, count, rng_);
                    for (int k = 0; k < count; ++k)
                    {
                        constraints_.push_back(
                            {constraint, agent, cells[static_cast<std::size_t>(k)], constraint->depth + 1});
                        node->tree.push_back(&constraints_.back());
                    }
                }
                fixed_.clear();
                for (const Constraint *c = constraint; c->parent != nullptr; c = c->parent)
                    fixed_.push_back({c->agent, c->cell});
                std::reverse(fixed_.begin(), fixed_.end());
                ++counters_.generatorCalls;
                if (!pibt_.next(node->config, order_, fixed_, rng_, next))
                    continue;
                Node *successor = makeNode(next, node, known);
                if (!known)
                {
                    node->neighbours.push_back({successor, successor->g - node->g});
                    open.push_back(successor);
                    continue;
                }
                if (successor == node)
                    continue;
                const bool linked = std::any_of(node->neighbours.begin(), node->neighbours.end(),
                                                [&](const auto &e) { return e.first == successor; });
                if (!linked)
                    node->neighbours.push_back({successor, edgeCost(node->config, successor->config)});
                open.push_back(successor);
                const long goalBefore = goal_ ? goal_->g : 0;
                if (!relax(node, stop))
                {
                    stopped = true;
                    break;
                }
                if (goal_ != nullptr && goal_->g < goalBefore)
                    considerGoal(goal_);
            }
            if (open.empty() && goal_ != nullptr)
                provedOptimal_ = true;
            if (goal_ != nullptr)
            {
                result.outcome = JointSearchResult::Solved;
                result.paths = bestPaths_;
            }
            else
                result.outcome = stopped ? JointSearchResult::Stopped : JointSearchResult::Exhausted;
            return result;
        }
    }  // namespace planners
}  // namespace fleet
