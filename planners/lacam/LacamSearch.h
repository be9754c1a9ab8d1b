/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LACAM_LACAMSEARCH_
#define FLEET_PLANNERS_LACAM_LACAMSEARCH_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <unordered_set>
#include <vector>

#include "planners/lacam/Guide.h"
#include "planners/lacam/Pibt.h"
#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfInstance.h"

namespace fleet
{
    namespace planners
    {
        /** \brief One anytime improvement: when (seconds since the planner's solve() began) and the plan's sum of
            costs. */
        struct LacamImprovement
        {
            double seconds;
            long sumOfCosts;
        };

        /** \brief What a LacamSearch reports while it runs (atomics: read by OMPL's progress thread). */
        struct LacamCounters
        {
            std::atomic<long> &highLevelNodes;
            std::atomic<long> &generatorCalls;
            std::atomic<long> &bestSumOfCosts;
            std::atomic<double> &firstSolutionSeconds;
            std::atomic<double> &bestSolutionSeconds;
        };

        /** \brief LaCAM* (Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI 2023;
            "Improving LaCAM for Scalable Eventually Optimal Multi-Agent Pathfinding", IJCAI 2023): a depth-first
            search over configurations (one cell per agent) whose successors come from PIBT under lazily generated
            low-level constraints (agent i at cell v, for the agents in the node's priority order). Every
            configuration is stored once; each high-level node's constraint tree, breadth-first, enumerates every
            successor eventually, so the search is complete: it ends with no solution only when every reachable
            configuration was exhausted. After the first goal configuration the search goes on (anytime): edges
            between configurations cost the number of agents not staying on their goals, nodes carry g (cost from
            the start, kept minimal by Dijkstra updates when a known configuration is reached again) and
            f = g + sum of BFS distances, and nodes whose f reaches the goal's g are discarded. Each plan found is
            scored by its sum of costs (each agent's last arrival) and kept when it beats the best so far. */
        class LacamSearch
        {
        public:
            struct Options
            {
                bool anytime{true};
                bool swap{true};                 ///< PIBT's swap technique
                bool dodge{true};                ///< pushed agents prefer cells off the pusher's shortest path
                double restartProbability{0.0};  ///< after the first plan: chance per step to resume at the start
                int guideRounds{0};              ///< rounds of Guides before the search (0: PIBT unguided)
                std::uint64_t seed{0};
                std::chrono::steady_clock::time_point clockStart{std::chrono::steady_clock::now()};
            };

            LacamSearch(const MapfInstance &instance, const Options &options, LacamCounters counters);
            ~LacamSearch();

            /** \brief Runs until the termination condition \e stop, exhaustion, or (anytime off) the first plan.
                Solved with the best plan found; Stopped when \e stop fired before any plan; Exhausted when the
                configurations reachable from the start contain no goal configuration. */
            JointSearchResult run(const std::function<bool()> &stop);

            /** \brief Every plan that improved the sum of costs, in order (strictly decreasing sums). */
            const std::vector<LacamImprovement> &improvements() const
            {
                return improvements_;
            }
            /** \brief True when the search space was exhausted after a plan was found: the best plan is optimal
                for the edge cost (agents not staying on their goals). */
            bool provedOptimal() const
            {
                return provedOptimal_;
            }

        private:
            struct Constraint;
            struct Node;
            struct NodeHash
            {
                std::size_t operator()(const Node *n) const;
            };
            struct NodeEqual
            {
                bool operator()(const Node *a, const Node *b) const;
            };

            Node *makeNode(std::vector<int> &config, Node *parent, bool &known);
            void computeOrder(const Node &node);
            long edgeCost(const std::vector<int> &from, const std::vector<int> &to) const;
            long heuristic(const std::vector<int> &config) const;
            /** Dijkstra from \e from over the neighbour edges, lowering g where a shorter way was found. */
            bool relax(Node *from, const std::function<bool()> &stop);
            void considerGoal(const Node *goal);
            double elapsed() const;

            const MapfInstance &instance_;
            Options options_;
            LacamCounters counters_;
            Pibt pibt_;
            std::unique_ptr<Guides> guides_;
            SplitMix64 rng_;
            std::vector<int> agentRank_;  ///< tie-break among equal priorities: larger start distance first
            std::vector<int> rankAgent_;
            std::deque<Node> nodes_;
            std::deque<Constraint> constraints_;
            std::unordered_set<Node *, NodeHash, NodeEqual> explored_;
            std::vector<int> order_;  ///< scratch: the expanded node's priority order
            std::vector<std::uint64_t> keys_;
            std::vector<CellConstraint> fixed_;
            Node *goal_{nullptr};
            long bestSoc_{-1};
            std::vector<CellPath> bestPaths_;
            std::vector<LacamImprovement> improvements_;
            bool provedOptimal_{false};
        };
    }  // namespace planners
}  // namespace fleet

#endif
