/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_CBSSEARCH_
#define FLEET_PLANNERS_CBS_CBSSEARCH_

#include <atomic>
#include <deque>
#include <map>
#include <functional>
#include <memory>
#include <vector>

#include "planners/cbs/Corridor.h"
#include "planners/cbs/Mdd.h"
#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfInstance.h"
#include "planners/mapf/PathConflicts.h"
#include "planners/search/ConflictTable.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Switches of the CBS improvements (all keep CBS optimal). */
        struct CbsOptions
        {
            bool prioritizeConflicts{true};     ///< split cardinal, then semi-cardinal conflicts first (ICBS)
            bool bypass{true};                  ///< adopt a child's path of equal cost and fewer conflicts (ICBS)
            bool conflictGraphHeuristic{true};  ///< CG heuristic: min vertex cover of the cardinal conflict graph
            bool dependencyGraph{false};  ///< DG: also join conflicting agents whose MDDs admit no conflict-free pair
            bool weightedDependencyGraph{true};  ///< WDG: weigh each DG edge by a two-agent CBS (Li et al. 2019)
            bool targetReasoning{true};     ///< split target conflicts on the finished agent's arrival (Li et al. 2020)
            bool corridorReasoning{true};   ///< split corridor conflicts by range constraints (Li et al. 2020)
            bool rectangleReasoning{true};  ///< split rectangle conflicts by barrier constraints (Li et al. 2019)
            int window{-1};  ///< >= 0: conflicts resolved only at steps 0 .. window (RHCR, Li et al. AAAI 2021)
        };

        /** \brief The two-level search of Conflict-Based Search (Sharon, Stern, Felner, Sturtevant, AIJ 2015) with
            the ICBS improvements (Boyarski et al., IJCAI 2015: conflict classification by MDDs, bypassing), the
            CG, DG and WDG heuristics (Felner et al., ICAPS 2018; Li et al., IJCAI 2019) and target, corridor and
            rectangle reasoning (Li et al., AAAI 2019, ICAPS 2020). Optimal for the sum of costs of docs/mapf-model.md
            §1. The
            low level is space-time A* (spaceTimeAStar) with a conflict avoidance table of the other agents'
            current paths. Deterministic: every tie is broken by a fixed order. */
        class CbsSearch
        {
        public:
            CbsSearch(const MapfInstance &instance, const CbsOptions &options, std::atomic<long> &highLevelExpanded,
                      std::atomic<long> &lowLevelExpanded);
            ~CbsSearch();

            JointSearchResult run(const std::function<bool()> &stop);

        private:
            struct Constraint
            {
                enum Kind
                {
                    Vertex,        ///< not on cell at t
                    Edge,          ///< not cell -> cell2 between t and t + 1
                    ArrivalAfter,  ///< final arrival after t
                    ArrivalBy,     ///< final arrival at or before t
                    Barrier,       ///< not on cell at any step >= t
                    Range          ///< not on cell at any step <= t
                };
                int agent;
                Kind kind;
                int cell;
                int cell2;
                int t;
            };
            struct Path
            {
                CellPath cells;
                std::unique_ptr<Mdd> mdd;
                int cost() const
                {
                    return static_cast<int>(cells.size()) - 1;
                }
            };
            enum Cardinality : unsigned char
            {
                Cardinal = 0,
                SemiCardinal = 1,
                NonCardinal = 2
            };
            struct Node
            {
                const Node *parent{nullptr};
                std::vector<Constraint> added;
                int replanned{-1};  // the agent whose path this node changed
                std::vector<Path *> paths;
                std::vector<PathConflict> conflicts;
                std::vector<unsigned char> cardinality;  // per conflict, once classified
                long g{0};
                long h{0};
                bool evaluated{false};
                long id{0};
            };

            AgentConstraints constraintsFor(const Node &node, int agent) const;
            Path *plan(const Node &node, int agent, const AgentConstraints &constraints,
                       const std::function<bool()> &stop, bool &stopped);
            void conflictsOf(const Node &node, int agent, std::vector<PathConflict> &out) const;
            const Mdd &mddOf(const Node &node, int agent);
            void evaluate(Node &node, const std::function<bool()> &stop);
            /** \brief The WDG heuristic (Li, Felner, Boyarski, Ma, Koenig, IJCAI 2019): the edge-weighted minimum
                vertex cover of the graph joining agents with a cardinal conflict or dependent MDDs, each edge
                weighted by pairWeight. */
            long weightedDependencyHeuristic(const Node &node, const std::vector<std::pair<int, int>> &cardinal,
                                             const std::function<bool()> &stop);
            /** \brief A lower bound on how much more than their current paths agents \e a and \e b cost together
                under their constraints in \e node: a CBS on the two agents alone, stopped after a fixed number of
                expansions with its smallest open f. Memoised per pair of current paths (a path's constraints
                only grow while it is kept, so an old value stays a lower bound). */
            int pairWeight(const Node &node, int a, int b, const std::function<bool()> &stop);
            std::size_t chooseConflict(const Node &node) const;
            Node *makeChild(Node &parent, std::vector<Constraint> added, int replan, const std::function<bool()> &stop,
                            bool &stopped);
            /** \brief True when no pair of paths from the two agents' MDDs is free of vertex and swap conflicts (the
                DG edge of Li et al., IJCAI 2019). Edge constraints are ignored (more pairs considered, so a
                "dependent" answer is always right); gives up (false) after a fixed number of joint states. */
            bool dependent(const Node &node, int a, int b);
            /** \brief The constraints of the two children that resolve \e c (target, corridor, rectangle or plain
                split); returns the agents the left and the right child replan. */
            std::pair<int, int> split(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                                      std::vector<Constraint> &right);
            /** \brief Corridor split (Li et al., ICAPS 2020) of a conflict on a corridor, tried on the stretches
                between the corridor's ends and the agents' goals on it (longest first): one agent may not stand
                on one end of the stretch, the other not on the other end, up to the latest steps at which either
                could still get there without meeting the other inside. False (nothing written) when no stretch
                gives two children that both change the current paths. */
            bool corridorSplit(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                               std::vector<Constraint> &right);
            /** \brief The split on one stretch. Sound for any stretch whose inside cells have degree 2: if agent a
                first reaches its end by its bound coming from inside, and b its end likewise, then, unless
                one crossed entirely before the other entered (excluded by the bounds), they meet inside. */
            bool stretchSplit(const Node &node, const PathConflict &c, const Corridor &corridor,
                              const CorridorStretch &stretch, std::vector<Constraint> &left,
                              std::vector<Constraint> &right);
            /** \brief The latest step \e agent may not stand on end \e side of \e stretch for, when \e other
                may not stand on the other end (before crossing first, or before arriving around). */
            int corridorBound(const Node &node, const CorridorStretch &stretch, int side, int agent, int other);
            /** \brief Rectangle split (Li, Harabor, Stuckey, Ma, Koenig, "Symmetry-breaking constraints for grid-based
                multi-agent path finding", AAAI 2019) of a vertex conflict both agents reach at their Manhattan
                distance from their starts, so both move monotonically (in the same quadrant) up to it. With a1 the
                agent entering the rectangle [Rs, Rg] from below and a2 from the left (after reflection), the
                children forbid a1 the top side and a2 the right side, each cell at the step the agent would reach
                it moving monotonically. Sound: two such paths that both reach their side on time cross inside
                the rectangle at the same step. False when \e c is no such conflict. */
            bool rectangleSplit(const Node &node, const PathConflict &c, std::vector<Constraint> &left,
                                std::vector<Constraint> &right) const;
            /** \brief The agent of \e c that is holding its goal (a target conflict), or -1. */
            int finishedAgent(const Node &node, const PathConflict &c) const;

            const MapfInstance &instance_;
            CbsOptions options_;
            std::atomic<long> &highLevelExpanded_;
            std::atomic<long> &lowLevelExpanded_;
            ConflictTable table_;
            std::vector<const Path *> inTable_;  ///< per agent, the path table_ holds (nullptr: none)
            SpaceTimeWorkspace ownWorkspace_;
            SpaceTimeWorkspace *workspace_{&ownWorkspace_};  ///< a two-agent search borrows its parent's
            std::vector<Constraint> rootConstraints_;        ///< constraints every node inherits (two-agent searches)
            long nodeLimit_{0};                              ///< stop after this many expansions (0: no limit)
            long lowerBound_{0};                             ///< largest f taken from the open list so far
            std::deque<std::unique_ptr<Node>> nodes_;
            std::deque<std::unique_ptr<Path>> paths_;
            std::map<std::pair<const Path *, const Path *>, bool> dependentCache_;
            std::map<std::pair<const Path *, const Path *>, int> pairWeightCache_;
            CorridorDistances corridorDistances_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
