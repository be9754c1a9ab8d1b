#ifndef FLEET_ALLOCATION_POLICIES_COORDINATEDPOLICY_
#define FLEET_ALLOCATION_POLICIES_COORDINATEDPOLICY_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>

#include "allocation/Allocator.h"
#include "allocation/execution/ActionDependencyGraph.h"
#include "core/ComponentSpec.h"
#include "core/Coordinator.h"
#include "planners/mapf/GridGraph.h"
#include "planners/regions/RegionGraph.h"
#include "planners/search/SafeIntervalTable.h"

namespace fleet
{
    /** \brief The paper's full stack (eq. 21): allocation (SCoBA, or the paper's ratio rule) -> conflict-free
        planning by a registered joint planner (PlannerRegistry; PM-CBS on the topometric region graph with its
        grid refinement by default) -> execution through the action dependency graph of the plan
        (execution::ActionDependencyGraph, Hönig et al. RA-L 2019).

        At every replanning event: tasks held by robots stay theirs (committed when the robot departed); the open
        tasks are allocated among the robots from where and when each will be free; every free robot takes the
        first task of its allocated plan; robots without work park in the nearest free cell of an open region.
        Then all robots are planned jointly by the OMPL planner named at construction (with plannerParams()) from
        the cells they are committed to: what the previous plan's graph allowed stays (a robot between two cells
        finishes its move and is planned from the cell it enters, still holding the cell it leaves until it is
        there); a robot without a previous plan, or whose belief is more than a cell from its committed cell (a
        counted event, offPlanStarts()), starts from the cell of its belief. PMCBS gets each robot's service,
        deadline and utility (robots leave their goals after the service); any other joint planner plans the MAPF
        instance (goals held). The fallback rules (docs/run.md, "Which planner planned"): an invalid instance (two
        robots in one cell, two robots sent to one cell), a planner timeout or failure, or a plan that fails the
        policy's cell check make every robot follow an independent path of the OMPL GridAStar planner;
        lastPlanSource() names the planner that produced the plan and the fallback. Every plan, the fallback's
        included, is executed through its action dependency graph: a robot starts a move into a cell only when
        its own previous move and the move out of that cell of the robot planned there before it have completed
        (mayProceed(), with completions from reached()), so no two robots are ever in one cell whatever the
        timing. The allocation plans with late-leg travel-time uncertainty (executed legs include turns and waits
        for other robots), or the scenario's `policy.travel_uncertainty`.

        The scenario's `policy.replan: changed` (docs/scenario.md) replans at an event only the robots whose plan
        the event changes: a robot without a plan, off its plan, whose task ended or was newly allocated, or (at a
        blocked event) waiting at a gate. The others keep their plans and their progress in the dependency graph;
        the changed robots are planned one after another by SIPP (planners::sipp, Phillips and Likhachev ICRA
        2011) against the kept plans, as timed from now, and the plans planned before them (committed tasks by
        deadline first, then new tasks, then parking), with conflicts resolved in the first `policy.window` steps
        only when given (rolling-horizon planning, Li et al. AAAI 2021). A robot SIPP finds no path for waits in its
        cell without a task; robots not planned when `policy.planning_budget` runs out keep their plans (or wait
        without a task); both are recorded in lastPlanSource().fallback. With `policy.replan: all` (the default)
        every robot is planned jointly at every event, the joint planner stopped by the same budget. */
    class CoordinatedPolicy : public Coordinator
    {
    public:
        /** \brief \e name: what the policy is called in outputs; \e allocator: a registered allocator and its
            parameters (created through the allocator registry); \e planner: a registered joint planner and its
            parameters ("PMCBS" plans on the region graph). Throws InputError("--allocator" / "--planner", ...)
            listing the choices for an unknown or unsuitable name, parameter or value. */
        CoordinatedPolicy(std::string name, const ComponentSpec &allocator, const ComponentSpec &planner);

        /** \brief OMPL parameters (name -> value, as the planner's declareParam declares them) given to the planner
            at every replanning event; checked against the planner by reset() (InputError). */
        void setPlannerParams(std::map<std::string, std::string> params)
        {
            plannerParams_ = std::move(params);
        }
        PlanSource lastPlanSource() const override
        {
            return source_;
        }

        std::string name() const override
        {
            return name_;
        }
        void reset(const World &world) override;
        /** \brief Plans every robot not in service: RobotPlan::cells is its route (the cell being left first for a
            robot between two cells), RobotPlan::times the planned time of reaching each of those cells. */
        std::vector<std::optional<RobotPlan>> plan(const Snapshot &snapshot) override;
        /** \brief Waypoint \e index of a plan is the centre of route cell index + offset (offset 1 for a robot
            that was between two cells when planned, 0 otherwise): true when the move into it has started or the
            action dependency graph lets it start now (it then starts). */
        bool mayProceed(int robot, std::size_t index, const Snapshot &snapshot) override;
        /** \brief Completes the move into waypoint \e index in the action dependency graph. */
        void reached(int robot, std::size_t index) override;
        /** \brief True: the action dependency graph holds every cell for one robot, so the separation guard only
            waits for the beliefs to narrow. */
        bool guardsSeparation() const override
        {
            return true;
        }

        /** \brief The action dependency graph of the current plan (routes start with each robot's committed
            cell, or the cell it is leaving). */
        const execution::ActionDependencyGraph &dependencyGraph() const
        {
            return graph_;
        }
        /** \brief Robots planned from the cell of their belief because it was more than a cell from the cell the
            previous plan committed them to. */
        int offPlanStarts() const
        {
            return offPlanStarts_;
        }
        /** \brief Plans whose action dependency graph has a cycle (robots on it wait for the next plan). */
        int cyclicPlans() const
        {
            return cyclicPlans_;
        }

        /** \brief The allocator, created through the allocator registry with its parameters. */
        const allocation::Allocator &allocator() const
        {
            return *allocator_;
        }
        /** \brief The joint planner's registered name and its parameters. */
        const std::string &plannerName() const
        {
            return plannerName_;
        }
        const std::map<std::string, std::string> &plannerParams() const
        {
            return plannerParams_;
        }

        /** \brief The region graph of the last PM-CBS plan (capacities as planned with), else the segmentation the
            parking rule uses; null before reset(). */
        const planners::RegionGraph *regionGraph() const
        {
            return plannedRegions_ ? plannedRegions_.get() : regions_.get();
        }
        /** \brief Per robot, the region path of every PM-CBS plan it was given, in order (for figures), read from
            the OMPL PMCBS planner's region plan. */
        const std::vector<std::vector<std::vector<int>>> &regionPaths() const
        {
            return regionPaths_;
        }
        /** \brief The travel-time model of the allocation: the scenario's `policy.travel_uncertainty`, else the
            late-leg default (docs/bench.md). Set by reset(). */
        const allocation::TravelModel &travelModel() const
        {
            return travelModel_;
        }
        /** \brief Replanning events whose robots fell back to independent GridAStar paths. */
        int fallbacks() const
        {
            return fallbacks_;
        }
        /** \brief How much is replanned at an event: every robot jointly, or only the robots the event changes. */
        enum class ReplanScope
        {
            All,
            Changed
        };
        ReplanScope replanScope() const
        {
            return scope_;
        }
        /** \brief Wall-clock seconds the planning of one event may take (`policy.planning_budget`). */
        double planningBudget() const
        {
            return budget_;
        }
        /** \brief Termination checks one event's planning may make (`policy.planning_work`; 0: none, the wall-clock
            budget alone). */
        long planningWork() const
        {
            return work_;
        }
        /** \brief Wall-clock seconds one allocation may take (`policy.allocation_budget`; 0: the allocator's own
            limits alone). */
        double allocationBudget() const
        {
            return allocationBudget_;
        }
        /** \brief Allocations that ran to the allocation budget (cut short, or over it for an allocator that cannot
            stop early). */
        int allocationBudgetCuts() const
        {
            return allocationCuts_;
        }
        /** \brief Events at which the planning budget ran out before every changed robot was planned. */
        int budgetOverruns() const
        {
            return budgetOverruns_;
        }
        /** \brief Robots for which SIPP found no path against the kept plans (they waited without a task). */
        int unplannedRobots() const
        {
            return unplanned_;
        }

        /** \brief PM-CBS plans whose refined cell paths met and were re-timed in the region corridors (the PMCBS
            planner's "cells repaired" rule). */
        int cellRepairs() const
        {
            return cellRepairs_;
        }

    private:
        struct Goal
        {
            Cell start;
            Cell goal;
            int task{-1};
            int holdSteps{0};  ///< steps to stay at the goal (service, or waiting for the release)
            bool park{false};
            double deadline{1e300};
            double utility{0.0};
        };

        /** \brief \e parked[r], when set, is the parking cell robot r keeps if the allocation gives it no task. */
        std::vector<Goal> chooseGoals(const Snapshot &snapshot, const std::vector<Cell> &starts,
                                      const std::vector<std::optional<Cell>> &parked = {});
        /** \brief policy.replan: changed (class comment). */
        std::vector<std::optional<RobotPlan>> planChanged(const Snapshot &snapshot);
        void readPolicyOptions(const World &world);
        /** \brief Per robot, the cell it is planned from; \e leaving[r] is set for a robot between two cells. */
        std::vector<Cell> committedStarts(const Snapshot &snapshot, std::vector<std::optional<Cell>> &leaving);
        void allocateOpenTasks(const Snapshot &snapshot, std::vector<Goal> &goals);
        /** \brief policy.candidates: cuts the allocation down to what this event concerns; false when no robot
            without a task is concerned (nothing to allocate). */
        bool boundProblem(const std::vector<Goal> &goals, std::vector<allocation::RobotStart> &robots,
                          std::vector<Task> &open);
        /** \brief Makes task \e j (an index) the goal of \e g, its service held after the arrival. */
        void assignTask(Goal &g, int j, double now) const;
        /** \brief The nearest cell to \e from of a region that holds several robots whose flag in \e taken (one per
            cell of the planning grid) is clear; \e from itself when there is none. */
        Cell parkingCell(const Cell &from, const std::vector<char> &taken) const;
        /** \brief Plans all robots with the named joint planner; false (source_.fallback says why) when a fallback
            rule applies. */
        bool planJointly(const std::vector<Goal> &goals, std::vector<std::vector<Cell>> &routes,
                         std::vector<std::vector<int>> &steps);
        void planIndependently(const std::vector<Goal> &goals, std::vector<std::vector<Cell>> &routes,
                               std::vector<std::vector<int>> &steps);

        std::string name_, allocatorName_, plannerName_;
        std::map<std::string, std::string> plannerParams_;  ///< the joint planner's parameters, by name
        const World *world_{nullptr};
        std::unique_ptr<allocation::Allocator> allocator_;
        allocation::TravelModel travelModel_;
        PlanSource source_;
        std::unique_ptr<planners::RegionGraph> regions_;               ///< segmentation for the parking rule
        std::shared_ptr<const planners::RegionGraph> plannedRegions_;  ///< the last PM-CBS plan's graph

        execution::ActionDependencyGraph graph_;  ///< the current plan's moves and their dependencies
        std::vector<std::size_t> offset_;         ///< per robot: route index of waypoint 0
        int offPlanStarts_{0};
        int cyclicPlans_{0};
        int fallbacks_{0};
        int cellRepairs_{0};
        ReplanScope scope_{ReplanScope::All};
        double budget_{0.5};
        long work_{0};  ///< policy.planning_work: termination checks per event (0: the wall clock alone)
        int window_{-1};
        int candidates_{0};  ///< policy.candidates: tasks per free robot and robots per task (0: all of them)
        int budgetOverruns_{0};
        int unplanned_{0};
        double allocationBudget_{0.0};  ///< policy.allocation_budget (s; 0: none)
        int allocationCuts_{0};
        std::unique_ptr<planners::GridGraph> gridGraph_;      ///< SIPP's graph of the planning grid
        std::unique_ptr<planners::SafeIntervalTable> table_;  ///< the kept plans, cleared at every event
        /** Per robot, of the graph's route: the absolute planned step (nominal-speed moves since t = 0) of each
            cell, the task of the plan (-1: parking or none) and whether it must be planned at the next event. */
        std::vector<std::vector<int>> absoluteSteps_;
        std::vector<int> planTask_;
        std::vector<char> mustPlan_;
        /** policy.candidates: per robot, whether an allocation left it without a task in settledCell_ (it takes
            part again when a task opens near it), and the ids of the tasks open at the last allocation. */
        std::vector<char> settled_;
        std::vector<Cell> settledCell_;
        std::unordered_set<int> openBefore_;
        /** Per robot, a task allocated to it at an event whose planning budget ran out before the robot was planned
            (its goal at the next event, while the task is open), or -1. */
        std::vector<int> reservedTask_;
        std::vector<std::vector<std::vector<int>>> regionPaths_;
    };
}  // namespace fleet

#endif
