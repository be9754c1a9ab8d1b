/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_CBS_CBSSEARCH_
#define FLEET_PLANNERS_CBS_CBSSEARCH_

#include <atomic>
#include <deque>
#include <map>
#include <functional>
#include <memory>
#include <vector>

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
            bool prioritizeConflicts{true};  ///< split cardinal, then semi-cardinal conflicts first (ICBS)
            bool bypass{true};               ///< adopt a child's path of equal cost and fewer conflicts (ICBS)
            bool conflictGraphHeuristic{true};  ///< CG heuristic: min vertex cover of the cardinal conflict graph
            bool dependencyGraph{false};  ///< DG: also join conflicting agents whose MDDs admit no conflict-free pair
            bool targetReasoning{true};  ///< split target conflicts on the finished agent's arrival (Li et al. 2020)
        };

        /** \brief The two-level search of Conflict-Based Search (Sharon, Stern, Felner, Sturtevant, AIJ 2015) with
            the ICBS improvements (Boyarski et al., IJCAI 2015: conflict classification by MDDs, bypassing) and the
            CG heuristic (Felner et al., ICAPS 2018). Optimal for the sum of costs of notes/mapf.md §1. The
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
                    Barrier        ///< not on cell at any step >= t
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
            void evaluate(Node &node);
            std::size_t chooseConflict(const Node &node) const;
            Node *makeChild(Node &parent, std::vector<Constraint> added, int replan, const std::function<bool()> &stop,
                            bool &stopped);
            /** \brief True when no pair of paths from the two agents' MDDs is free of vertex and swap conflicts (the
                DG edge of Li et al., IJCAI 2019). Edge constraints are ignored (more pairs considered, so a
                "dependent" answer is always right); gives up (false) after a fixed number of joint states. */
            bool dependent(const Node &node, int a, int b);
            /** \brief The agent of \e c that is holding its goal (a target conflict), or -1. */
            int finishedAgent(const Node &node, const PathConflict &c) const;
            void addToTable(const Node &node, int except);
            void removeFromTable(const Node &node, int except);

            const MapfInstance &instance_;
            CbsOptions options_;
            std::atomic<long> &highLevelExpanded_;
            std::atomic<long> &lowLevelExpanded_;
            ConflictTable table_;
            SpaceTimeWorkspace workspace_;
            std::deque<std::unique_ptr<Node>> nodes_;
            std::deque<std::unique_ptr<Path>> paths_;
            std::map<std::pair<const Path *, const Path *>, bool> dependentCache_;
        };
    }  // namespace planners
}  // namespace fleet

#endif
