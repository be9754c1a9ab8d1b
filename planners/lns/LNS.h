/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LNS_LNS_
#define FLEET_PLANNERS_LNS_LNS_

#include <atomic>
#include <chrono>
#include <string>

#include "planners/mapf/JointPlanner.h"

namespace fleet
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(LNS);

        /**
           @anchor LNS
           @par Short description
           MAPF-LNS (Li, Chen, Harabor, Stuckey, Koenig, IJCAI 2021): anytime improvement of a plan by large
           neighbourhood search. The initial plan comes from LaCAM (`init=0`, complete, anytime off), from
           prioritized planning by SIPP (`init=1`), or from the collision repair of MAPF-LNS2 (`init=2`, Li et al.,
           AAAI 2022; see collisionRepair(): prioritized planning by SIPPS that never fails, its collisions then
           repaired by LNS; `initw` is SIPPS's cost limit per agent, as a multiple of the shortest path), or from both
           (`init=3`): LaCAM's plan is improved at once while the collision repair runs on a second thread, and the
           repaired plan replaces the one being improved when it is done and cheaper, so the answer depends on when
           the repair finishes, even under a counted work budget; with `anytime` off the repair runs after LaCAM on
           the same thread, before the iterations, and the answer does not depend on the machine's speed. Each
           iteration picks a neighbourhood of `neighbourhood` agents by one of four heuristics, chosen by roulette over
           adaptive weights (ALNS: a heuristic's weight moves toward the cost it saved, with reaction factor
           `reaction`):
           - random walk (agent-based): the agent with the largest delay (cost minus BFS distance) not picked
             lately, plus the agents met by up to `walks` random space-time walks from its path that could shorten
             it;
           - intersection (map-based): agents visiting the junction cells (degree >= 3) found by a breadth-first
             search from a random junction;
           - map region: agents visiting a square region around a random free cell, grown until it holds enough.
           - goal crossing (target reasoning): the most delayed agent, not picked lately, whose goal other agents
             occupy after its shortest arrival, and those agents (latest first); it is replanned first, so that it
             takes its goal early and they go around it (its arrival cannot come before they leave its goal).
           The neighbourhood's paths are removed, and its agents are replanned in a random order by SIPP against the
           rest (a SafeIntervalTable); the new paths are kept when their sum of costs is lower, else the old ones
           are restored (the other heuristics replan in a random order). With `init=0` LaCAM's PIBT follows `guide`
           rounds of guide paths (see Guides). With `anytime` on (the default) it iterates until the termination
           condition fires and returns the best plan; with it off it runs exactly `iterations` iterations (so the result
           does not depend on the machine's speed). Progress properties: "best sum of costs INTEGER", "first solution
           time REAL", "best solution time REAL" (seconds since solve() began; -1 before), "iterations INTEGER", and
           with `init=2` and 3 "initial collisions INTEGER" and "collision repairs INTEGER", with `init=3` "collision
           repair adopted time REAL" (-1 while LaCAM's plan is the one improved). "high level expanded" counts
           iterations, "low level expanded" SIPP expansions.
           @par Parameters
           `init` (0 LaCAM, 1 PrioritizedPlanning, 2 collision repair, 3 LaCAM and collision repair; 0), `guide` (0 ..
           10, 2), `initw` (1 .. 10, 10), `repairs` (collision repairs before init=2 gives up, 0 = until the termination
           condition; 0), `neighbourhood` (2 .. 128, 8; also the collision-repair neighbourhood), `adaptive` (0/1, 1:
           sizes 2, 4, 8, ... up to `neighbourhood` by a roulette over weights that follow the cost saved per agent
           replanned, with the same reaction factor), `reaction` (0 .. 1, 0.01), `walks` (1 .. 1000, 10), `anytime`
           (0/1, 1), `iterations` (used with anytime off, 100), `seed`.
           @par External documentation
           J. Li, Z. Chen, D. Harabor, P. J. Stuckey, S. Koenig, Anytime Multi-Agent Path Finding via Large
           Neighborhood Search, IJCAI 2021. M. Phillips, M. Likhachev, SIPP, ICRA 2011.
        */
        class LNS : public JointPlanner
        {
        public:
            explicit LNS(const ob::SpaceInformationPtr &si);

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
            void clear() override;

            void setInit(int v);
            int getInit() const
            {
                return init_;
            }
            /** \brief Rounds of guide paths for the LaCAM initial plan (init=0; 0: PIBT unguided). */
            void setGuide(int rounds);
            int getGuide() const
            {
                return guide_;
            }
            /** \brief Cost limit of SIPPS per agent in the collision-repair initial plan (init=2), as a multiple of
               the agent's shortest path (at least until the agent's goal is free for good). */
            void setInitW(double w);
            double getInitW() const
            {
                return initW_;
            }
            /** \brief Collision repairs of init=2 before it gives up (0: until the termination condition). */
            void setRepairs(int n);
            int getRepairs() const
            {
                return repairs_;
            }
            void setNeighbourhood(int n);
            int getNeighbourhood() const
            {
                return neighbourhood_;
            }
            void setReaction(double r);
            double getReaction() const
            {
                return reaction_;
            }
            /** \brief Random walks from the chosen agent's path per random-walk neighbourhood. */
            void setWalks(int n);
            int getWalks() const
            {
                return walks_;
            }
            /** \brief Neighbourhood sizes 2, 4, 8, ... up to `neighbourhood` by adaptive roulette (else always
                `neighbourhood`). */
            void setAdaptive(bool v)
            {
                adaptive_ = v;
            }
            bool getAdaptive() const
            {
                return adaptive_;
            }
            void setAnytime(bool v)
            {
                anytime_ = v;
            }
            bool getAnytime() const
            {
                return anytime_;
            }
            void setIterations(int n);
            int getIterations() const
            {
                return iterations_;
            }
            void setSeed(unsigned int seed)
            {
                seed_ = seed;
            }
            unsigned int getSeed() const
            {
                return seed_;
            }

        protected:
            JointSearchResult solveInstance(const MapfInstance &instance, const std::function<bool()> &stop) override;

        private:
            void resetRecords();
            int init_{0};
            int guide_{2};
            double initW_{10.0};
            int repairs_{0};
            int neighbourhood_{8};
            double reaction_{0.01};
            int walks_{10};
            bool adaptive_{true};
            bool anytime_{true};
            int iterations_{100};
            unsigned int seed_{0};
            std::chrono::steady_clock::time_point solveStart_;
            std::atomic<long> bestSumOfCosts_{-1};
            std::atomic<double> firstSolutionSeconds_{-1.0};
            std::atomic<double> bestSolutionSeconds_{-1.0};
            std::atomic<long> iterationsDone_{0};
            std::atomic<long> initialCollisions_{0};
            std::atomic<long> collisionRepairs_{0};
            std::atomic<double> repairAdoptedSeconds_{-1.0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
