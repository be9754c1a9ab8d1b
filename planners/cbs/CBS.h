/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_CBS_
#define FLEET_PLANNERS_CBS_CBS_

#include "planners/cbs/CbsSearch.h"
#include "planners/mapf/JointPlanner.h"

namespace fleet
{
    namespace planners
    {
        OMPL_CLASS_FORWARD(CBS);

        /**
           @anchor CBS
           @par Short description
           Conflict-Based Search over a JointGridStateSpace: a best-first search over a constraint tree whose
           nodes hold one path per agent; a node's paths are found by space-time A* under the node's vertex and
           edge constraints, and a node with a conflict is split into two children that each forbid one of the
           two agents the conflicting step. Optimal for the sum of costs of docs/mapf-model.md §1; complete on solvable
           instances (on unsolvable ones it ends by the instance pre-check or by the termination condition).
           With the ICBS improvements (MDD-based conflict classification, cardinal conflicts first, bypassing),
           the CG, DG or WDG heuristic (the default WDG weighs each dependent pair by a two-agent CBS, Li et al.
           IJCAI 2019), target reasoning (Li et al., ICAPS 2020: a conflict with an agent that holds its goal is
           split into "it arrives after t" and "it arrives by t, and the other agent may not be there from t on"),
           corridor reasoning (Li et al., ICAPS 2020: range constraints on a corridor's ends) and rectangle
           reasoning (Li et al., AAAI 2019: barrier constraints on a rectangle's exit sides).
           Parameters: `prioritize_conflicts`, `bypass`, `heuristic` (0 none, 1 CG, 2 DG, 3 WDG),
           `target_reasoning`, `corridor_reasoning`, `rectangle_reasoning`, `window` (0 = none; W > 0: windowed
           planning as in RHCR, Li et al. AAAI 2021: conflicts resolved only at steps 0 .. W, paths may conflict
           later; no optimality is claimed for the windowed plan).
           @par External documentation
           G. Sharon, R. Stern, A. Felner, N. Sturtevant, Conflict-based search for optimal multi-agent
           pathfinding, Artificial Intelligence 219, 2015. DOI: 10.1016/j.artint.2014.11.006 \n
           E. Boyarski et al., ICBS: Improved Conflict-Based Search Algorithm for Multi-Agent Pathfinding, IJCAI
           2015. \n A. Felner et al., Adding Heuristics to Conflict-Based Search for Multi-Agent Path Finding,
           ICAPS 2018. \n J. Li, A. Felner, E. Boyarski, H. Ma, S. Koenig, Improved Heuristics for Multi-Agent Path
           Finding with Conflict-Based Search, IJCAI 2019. \n J. Li, D. Harabor, P. Stuckey, H. Ma, S. Koenig,
           Symmetry-Breaking Constraints for Grid-Based Multi-Agent Path Finding, AAAI 2019. \n J. Li, G. Gange,
           D. Harabor, P. Stuckey, H. Ma, S. Koenig, New Techniques for Pairwise Symmetry Breaking in Multi-Agent
           Path Finding, ICAPS 2020.
        */
        class CBS : public JointPlanner
        {
        public:
            explicit CBS(const ob::SpaceInformationPtr &si);

            void setPrioritizeConflicts(bool v)
            {
                options_.prioritizeConflicts = v;
            }
            bool getPrioritizeConflicts() const
            {
                return options_.prioritizeConflicts;
            }
            void setBypass(bool v)
            {
                options_.bypass = v;
            }
            bool getBypass() const
            {
                return options_.bypass;
            }
            /** \brief Split target conflicts (an agent run over on its goal after arriving) on the arrival time. */
            void setTargetReasoning(bool v)
            {
                options_.targetReasoning = v;
            }
            bool getTargetReasoning() const
            {
                return options_.targetReasoning;
            }
            /** \brief Split conflicts inside a corridor by range constraints on its ends (Li et al., ICAPS 2020). */
            void setCorridorReasoning(bool v)
            {
                options_.corridorReasoning = v;
            }
            bool getCorridorReasoning() const
            {
                return options_.corridorReasoning;
            }
            /** \brief Split rectangle conflicts by barrier constraints (Li et al., AAAI 2019). */
            void setRectangleReasoning(bool v)
            {
                options_.rectangleReasoning = v;
            }
            bool getRectangleReasoning() const
            {
                return options_.rectangleReasoning;
            }
            /** \brief 0: no high-level heuristic; 1: CG (minimum vertex cover of the cardinal conflict graph); 2: DG
                (also pairs whose MDDs admit no conflict-free combination); 3: WDG (the DG edges weighted by a
                two-agent CBS, minimum weighted vertex cover); DG and WDG from Li et al., IJCAI 2019. */
            void setHeuristic(int h);
            int getHeuristic() const
            {
                if (!options_.conflictGraphHeuristic)
                    return 0;
                return options_.weightedDependencyGraph ? 3 : (options_.dependencyGraph ? 2 : 1);
            }
            /** \brief 0 = no window; W > 0: conflicts resolved only at steps 0 .. W (RHCR); the plan is then
                optimal only for the windowed conflicts. */
            void setWindow(int w);
            int getWindow() const
            {
                return options_.window > 0 ? options_.window : 0;
            }

        protected:
            JointSearchResult solveInstance(const MapfInstance &instance, const std::function<bool()> &stop) override;

        private:
            CbsOptions options_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
