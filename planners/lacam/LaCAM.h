/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LACAM_LACAM_
#define FLEET_PLANNERS_LACAM_LACAM_

#include <chrono>
#include <cstdint>
#include <mutex>
#include <vector>

#include "planners/lacam/LacamSearch.h"
#include "planners/mapf/JointPlanner.h"

namespace fleet
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(LaCAM);

        /**
           @anchor LaCAM
           @par Short description
           LaCAM* over a JointGridStateSpace: a depth-first search over configurations whose successors come from
           PIBT under lazily generated constraints, complete (ABORT: the reachable configurations hold no goal
           configuration) and, with `anytime` on, eventually optimal for the number of agent-steps off the goal:
           after the first plan, found as fast as the search goes, it keeps improving until the termination
           condition fires, and reports the best plan by sum of costs (each agent's last arrival). Parameters:
           `anytime` (0: return the first plan), `swap` (PIBT's swap technique of LaCAM*, for agents that must pass
           each other in corridors), `dodge` (an agent pushed by PIBT prefers cells off its pusher's shortest path,
           so it steps aside at a junction instead of being driven ahead through the next corridor), `restart` (after
           the first plan, the chance per search step of resuming at the start configuration, so that the improvement
           phase revisits early decisions; 0 = plain depth-first LaCAM*), `guide` (rounds of Guides before the search:
           collision-avoiding shortest guide paths whose next cell PIBT prefers among the cells equally near the goal,
           after LaCAM3's space utilization optimization; 0 = off, the default), `seed` (PIBT's and the constraint
           order's random tie-breaking: the same seed gives the same search, so the same plan whenever the search ends
           by itself, with anytime off or on exhaustion; an anytime run cut by its time limit returns the best plan
           found by then). Progress properties "best sum of costs INTEGER" (-1 before the first plan) "first solution
           time REAL" and "best solution time REAL" (seconds since solve() began at the first plan and at the last
           improvement, -1 before), so benchmark logs show the anytime curve; improvements() lists every improvement
           with its time. "high level expanded" counts the configurations stored, "low level expanded" the PIBT calls.
           @par External documentation
           K. Okumura, LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding, AAAI 2023.
           K. Okumura, Improving LaCAM for Scalable Eventually Optimal Multi-Agent Pathfinding, IJCAI 2023.
           K. Okumura, Engineering LaCAM*: Towards Real-Time, Large-Scale, and Near-Optimal Multi-Agent Pathfinding,
           AAMAS 2024.
           K. Okumura, M. Machida, X. Défago, Y. Tamura, Priority Inheritance with Backtracking for Iterative
           Multi-agent Path Finding, Artificial Intelligence 310, 2022.
        */
        class LaCAM : public JointPlanner
        {
        public:
            explicit LaCAM(const ob::SpaceInformationPtr &si);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;

            void setAnytime(bool v)
            {
                anytime_ = v;
            }
            bool getAnytime() const
            {
                return anytime_;
            }
            void setSwap(bool v)
            {
                swap_ = v;
            }
            bool getSwap() const
            {
                return swap_;
            }
            void setDodge(bool v)
            {
                dodge_ = v;
            }
            bool getDodge() const
            {
                return dodge_;
            }
            void setRestart(double p);
            double getRestart() const
            {
                return restart_;
            }
            void setSeed(unsigned int seed)
            {
                seed_ = seed;
            }
            unsigned int getSeed() const
            {
                return seed_;
            }

            /** \brief The last solve's improvements (time since solve() began, sum of costs), strictly
                decreasing in sum of costs. */
            std::vector<LacamImprovement> improvements() const;
            /** \brief Whether the last solve found a plan and then exhausted the search space: its best plan is
                optimal for the number of agent-steps off the goal. */
            bool provedOptimal() const
            {
                return provedOptimal_;
            }

            /** \brief Rounds of guide paths computed before the search (0: PIBT unguided). */
            void setGuide(int rounds);
            int getGuide() const
            {
                return guide_;
            }

        protected:
            JointSearchResult solveInstance(const MapfInstance &instance, const std::function<bool()> &stop) override;

        private:
            /** \brief Forgets the records of the previous solve (best cost, times, improvements). */
            void resetRecords();
            bool anytime_{true};
            bool swap_{true};
            bool dodge_{true};
            double restart_{0.01};
            int guide_{0};
            unsigned int seed_{0};
            std::chrono::steady_clock::time_point solveStart_;
            std::atomic<long> bestSumOfCosts_{-1};
            std::atomic<double> firstSolutionSeconds_{-1.0};
            std::atomic<double> bestSolutionSeconds_{-1.0};
            mutable std::mutex improvementsMutex_;
            std::vector<LacamImprovement> improvements_;
            std::atomic<bool> provedOptimal_{false};
        };
    }  // namespace planners
}  // namespace fleet

#endif
