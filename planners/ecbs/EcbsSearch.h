/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_ECBS_ECBSSEARCH_
#define FLEET_PLANNERS_ECBS_ECBSSEARCH_

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/mapf/PathConflicts.h"
#include "planners/search/ConflictTable.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        /** \brief How the high level of EcbsSearch picks the next constraint-tree node. */
        enum class EcbsHighLevel
        {
            /** Focal search (Barer et al., SoCS 2014): among open nodes with cost <= w * min LB, the fewest
                conflicts. */
            Focal,
            /** Explicit estimation search (Thayer and Ruml, IJCAI 2011) as in EECBS (Li, Ruml, Koenig, AAAI 2021):
                CLEANUP by LB, OPEN by an estimated cost f^ = cost + c * conflicts, FOCAL = {N in OPEN : f^(N) <=
                w * min f^} by conflicts (the distance to go d); the FOCAL top if its cost <= w * min LB, else the
                OPEN top if its cost is, else the CLEANUP top. c = mean one-step LB error / (1 - mean one-step
                distance error), corrected online from each expanded node's best child. */
            ExplicitEstimation
        };

        /** \brief Enhanced CBS (Barer, Sharon, Stern, Felner, SoCS 2014): focal search at both levels with one
            suboptimality factor w. The low level returns, for the replanned agent, a path within w of its optimum
            under its constraints (fewest conflicts with the other agents' paths among those) and f_min, a lower
            bound on that optimum. A constraint-tree node's LB is the sum of its agents' bounds; every node costs at
            most w times its LB, and the high level (EcbsHighLevel) only expands nodes of cost <= w * min LB over
            open nodes, so the plan's sum of costs is at most w times the optimum (docs/mapf-model.md §1).
            Deterministic tie-breaking throughout. */
        class EcbsSearch
        {
        public:
            EcbsSearch(const MapfInstance &instance, double w, bool bypass, std::atomic<long> &highLevelExpanded,
                       std::atomic<long> &lowLevelExpanded);
            ~EcbsSearch();

            JointSearchResult run(const std::function<bool()> &stop);
            /** \brief >= 0: conflicts resolved only at steps 0 .. \e window (RHCR); -1 (default): all. */
            void setWindow(int window)
            {
                window_ = window;
            }
            void setHighLevel(EcbsHighLevel h)
            {
                highLevel_ = h;
            }
            /** \brief min LB over open nodes when the search ended: SoC* >= this (the certificate of the bound). */
            long lowerBound() const
            {
                return lowerBound_;
            }

        private:
            struct Constraint
            {
                int agent;
                PathConflict::Type type;
                int cell;
                int cell2;
                int t;
            };
            struct Path
            {
                CellPath cells;
                int lowerBound{0};
                int cost() const
                {
                    return static_cast<int>(cells.size()) - 1;
                }
            };
            struct Node
            {
                const Node *parent{nullptr};
                Constraint added{};
                bool hasConstraint{false};
                std::vector<const Path *> paths;
                std::vector<PathConflict> conflicts;
                long cost{0};
                long lb{0};
                long costToGo{0};  ///< explicit estimation: the estimated cost still to add (f^ = cost + costToGo)
                long id{0};
                bool closed{false};
                long fHat() const
                {
                    return cost + costToGo;
                }
                long distance() const
                {
                    return static_cast<long>(conflicts.size());
                }
            };
            class Lists;
            class FocalLists;
            class ExplicitEstimationLists;

            const Path *plan(const Node &node, int agent, const std::function<bool()> &stop, bool &stopped);
            Node *makeChild(Node &parent, const Constraint &c, const std::function<bool()> &stop, bool &stopped);

            const MapfInstance &instance_;
            double w_;
            bool bypass_;
            int window_{-1};
            EcbsHighLevel highLevel_{EcbsHighLevel::Focal};
            std::atomic<long> &highLevelExpanded_;
            std::atomic<long> &lowLevelExpanded_;
            ConflictTable table_;
            std::vector<const Path *> inTable_;  ///< per agent, the path table_ holds (nullptr: none)
            SpaceTimeWorkspace workspace_;
            std::deque<std::unique_ptr<Node>> nodes_;
            std::deque<std::unique_ptr<Path>> paths_;
            long lowerBound_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
