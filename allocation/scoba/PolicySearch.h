#ifndef FLEET_ALLOCATION_SCOBA_POLICYSEARCH_
#define FLEET_ALLOCATION_SCOBA_POLICYSEARCH_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "allocation/AllocationProblem.h"
#include "allocation/Allocator.h"
#include "allocation/TaskSet.h"

namespace fleet
{
    namespace allocation
    {
        namespace scoba
        {
            /** \brief Thrown by PolicySearch when it would solve more states than its cap. */
            struct StateCapReached
            {
            };

            /** \brief SCoBA's low layer (docs/scoba.md §3): the exact expected-utility-optimal policy of one
                robot over an allowed task set, by branch-and-bound expectimax over states (l, t, R).

                Bound UB(l, t, R): over the tasks of R still feasible from (l, t) with the fastest travel, the
                fractional knapsack of the gains p_ij u_j with the expected time w_j an on-time attempt uses (fastest
                leg in from a possible predecessor, plus p Delta + (1 - p) Delta^f) and capacity latest deadline - t
                (plus the saving of the one first leg from l). Every branch spends disjoint legs and services in that
                interval, so the bound is admissible.

                Search: pruning at max nodes, and Star1-style cut-offs at chance nodes (B. W. Ballard, "The *-minimax
                search procedure for trees containing chance nodes", Artificial Intelligence 21, 1983): a branch is
                searched with the alpha that its attempt needs to beat the best sibling, the other branches at their
                bounds. An entry is exact when its value is above the alpha it was solved with, otherwise a flagged
                fail-low upper bound that is re-solved when a query needs more; values and policies are read from
                exact entries only. The memo is shared by every high-level node of one planning epoch (and by all
                robots when p_ij does not depend on the robot).

                Actions are STOP (value 0) and "travel to j and attempt it" for j in R on time in some travel
                outcome with p_ij u_j > 0 (zero-gain attempts are not actions, defect 9). Ties: value within a
                tolerance, then earlier start, then smaller id. */
            class PolicySearch
            {
            public:
                explicit PolicySearch(const AllocationProblem &problem);

                /** \brief Hard limit on the states solved; beyond it a query throws StateCapReached (the memo
                    stays valid, so queries answered from it still work). */
                void setStateCap(std::size_t cap)
                {
                    stateCap_ = cap;
                }

                /** \brief Wall-clock limit: a query that would solve a new state after \e deadline throws
                    StateCapReached (checked every 64 new states); timedOut() then says so. */
                void setDeadline(std::chrono::steady_clock::time_point deadline)
                {
                    deadline_ = deadline;
                    hasDeadline_ = true;
                }
                bool timedOut() const
                {
                    return timedOut_;
                }

                /** \brief V_i*(allowed): the optimal expected utility of robot \e robot limited to \e allowed. */
                double value(std::size_t robot, const TaskSet &allowed);
                /** \brief The admissible bound UB >= V_i*(allowed) at the robot's start (the fractional knapsack
                    above), without search; \e fractions gets the knapsack's share x_j in [0, 1] of each task. */
                double rootBound(std::size_t robot, const TaskSet &allowed, std::vector<double> &fractions);
                /** \brief USED(pi): tasks attempted on the branches of positive probability of the optimal policy. */
                TaskSet used(std::size_t robot, const TaskSet &allowed);
                /** \brief Per task index, the probability that the optimal policy attempts it on time (the
                    expected number of on-time attempts; 0 for the tasks it never attempts). */
                std::vector<double> attemptProbabilities(std::size_t robot, const TaskSet &allowed);
                /** \brief The policy as a tree (shared sub-policies are written once), at most \e maxNodes nodes. */
                PolicyTree tree(std::size_t robot, const TaskSet &allowed, std::size_t maxNodes);
                /** \brief The task indices of the nominal branch: nominal travel, success where p > 0. */
                std::vector<int> nominalRoute(std::size_t robot, const TaskSet &allowed);
                /** \brief The tasks that can be on time for \e robot from its start (the root allowed set). */
                TaskSet feasibleFromStart(std::size_t robot);
                /** \brief Number of states solved (memo entries). */
                std::size_t statesSolved() const
                {
                    return memo_.size();
                }
                /** \brief Counts the visits at which UB < V was observed (must stay 0: the bound is admissible). */
                std::size_t boundViolations() const
                {
                    return boundViolations_;
                }

            private:
                struct Key
                {
                    int loc;  ///< task index, or -(robot + 1) for a robot's start cell
                    double t;
                    int profile;  ///< success profile: the robot when p_ij depends on it, else 0
                    TaskSet remaining;
                    bool operator==(const Key &o) const
                    {
                        return loc == o.loc && t == o.t && profile == o.profile && remaining == o.remaining;
                    }
                };
                struct KeyHash
                {
                    std::size_t operator()(const Key &k) const;
                };
                /** A solved state. Exact: \e value is V and \e action the optimal first step. Otherwise the search
                    stopped early at the alpha it was asked with: V <= value <= alpha (a fail-low upper bound). */
                struct Entry
                {
                    double value;
                    int action;  ///< task index, -1 = stop
                    bool exact;
                };
                /** One outcome of attempting a task: probability, success flag, where the robot is free. */
                struct Outcome
                {
                    double probability;
                    double arrival;
                    double start;
                    double freeAt;
                    bool onTime;
                    bool success;
                };

                Key rootKey(std::size_t robot, const TaskSet &allowed);
                double travel(int loc, std::size_t robot, std::size_t j) const;
                bool possiblyOnTime(int loc, std::size_t robot, double t, std::size_t j) const;
                const TaskSet &possiblyOnTimeSet(int loc, double t) const;
                double earliestStart(int loc, std::size_t robot, double t, std::size_t j) const;
                Key successor(const Key &k, std::size_t robot, std::size_t j, double t) const;
                std::vector<Outcome> outcomes(const Key &k, std::size_t robot, std::size_t j) const;
                double bound(const Key &k, std::size_t robot, std::vector<double> *fractions = nullptr) const;
                /** Outcomes of an attempt leading to one next state: probability, expected utility earned, UB(next). */
                struct Branch
                {
                    double probability;
                    double gain;
                    Key next;
                    double bound;  ///< UB(next)
                };
                /** An attempt considered at a max node, with Q_UB = sum over branches of p (gain + UB(next)). */
                struct Candidate
                {
                    double bound;
                    double start;  ///< earliest start (tie rule)
                    std::size_t task;
                    std::vector<Branch> branches;
                };
                static constexpr double kExact = -std::numeric_limits<double>::infinity();

                Candidate candidate(const Key &k, std::size_t robot, std::size_t j) const;
                /** Q of \e c into \e q; false (and an upper bound in \e q, at most about \e cut) when the search of
                    its branches showed Q <= cut. */
                bool evaluate(const Candidate &c, std::size_t robot, double cut, double &q);
                /** The state's entry: exact if its value is above \e alpha, else possibly a fail-low bound. */
                const Entry &solve(const Key &k, std::size_t robot, double alpha);

                const AllocationProblem &problem_;
                std::unordered_map<Key, Entry, KeyHash> memo_;
                std::unordered_map<Key, TaskSet, KeyHash> usedCache_;  ///< USED of the policies from root states
                std::size_t boundViolations_{0};
                std::size_t stateCap_{static_cast<std::size_t>(-1)};
                std::chrono::steady_clock::time_point deadline_{};
                bool hasDeadline_{false};
                bool timedOut_{false};
                std::vector<double> latestDeparture_;  ///< [(loc + robots) * tasks + j]
                /** Per location (built on its first use by possiblyOnTimeSet()): latest departures descending, and
                    the sets of the first k tasks in that order, k = 0..tasks. */
                mutable std::vector<std::vector<double>> sortedLatest_;
                mutable std::vector<std::vector<TaskSet>> prefixSets_;
                /** Time-capacity bound data per success profile: tasks by p u / w descending, and w_j, the least
                    time an on-time attempt of j uses in expectation (fastest leg in from a possible predecessor
                    plus p Delta + (1 - p) Delta^f). */
                void buildCapacityBound();
                std::vector<std::vector<std::size_t>> ratioOrder_;
                std::vector<std::vector<std::size_t>> ratioRank_;  ///< position of each task in ratioOrder_
                std::vector<double> firstLegSaving_;               ///< [(loc + robots) * tasks + j]
                mutable std::vector<std::uint64_t> rankScratch_;   ///< the tasks of a state by rank (bound)
                std::vector<std::vector<double>> weight_;
                std::vector<double> fastestLegIn_;  ///< fastest leg into j from a task or start that can precede it
            };
        }  // namespace scoba
    }      // namespace allocation
}  // namespace fleet

#endif
