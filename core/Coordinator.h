#ifndef FLEET_CORE_COORDINATOR_
#define FLEET_CORE_COORDINATOR_

#include <optional>
#include <string>
#include <vector>

#include "core/Localizer.h"
#include "core/Task.h"
#include "core/World.h"

namespace fleet
{
    /** \brief Why the episode asks the coordinator for a plan. */
    enum class ReplanReason
    {
        Start,         ///< the episode begins
        TaskResolved,  ///< a service finished (success or failure) or a task expired
        TaskReleased,  ///< a task's release time passed (and, with reveal at release, it became known)
        Deviation,     ///< a robot is farther from its plan than the tolerance
        Blocked,       ///< a robot waited at an execution gate for too long
        Unfinished     ///< the previous plan() left robots without a new plan (PlanSource::unfinished)
    };

    enum class TaskStatus
    {
        Hidden,     ///< not yet known to the policy (reveal at release)
        Open,       ///< known, nobody holds it
        Held,       ///< a robot is on its way to it
        InService,  ///< a robot is serving it
        Succeeded,
        Failed,  ///< served inside the window, but the success draw failed
        Expired  ///< can no longer be finished by its deadline (includes robots that arrived too late)
    };

    inline bool resolved(TaskStatus s)
    {
        return s == TaskStatus::Succeeded || s == TaskStatus::Failed || s == TaskStatus::Expired;
    }

    enum class RobotActivity
    {
        Idle,     ///< no plan
        Moving,   ///< following waypoints
        Waiting,  ///< at its task before the release time, or held at an execution gate
        Serving   ///< at its task, service in progress
    };

    /** \brief What a coordinator sees of one robot: its belief, never the true pose. */
    struct RobotView
    {
        Belief belief;
        RobotActivity activity{RobotActivity::Idle};
        int task{-1};             ///< index into World::tasks of the task it holds, or -1
        double busyUntil{0.0};    ///< end of the current service (when Serving)
        std::size_t waypoint{0};  ///< index of the waypoint it is heading to
    };

    /** \brief The state of the episode at a replanning event. */
    struct Snapshot
    {
        int step{0};
        double time{0.0};
        ReplanReason reason{ReplanReason::Start};
        std::vector<RobotView> robots;
        std::vector<TaskStatus> tasks;  ///< per World::tasks index
        std::vector<int> holder;        ///< robot holding each task, or -1
    };

    /** \brief A robot's route: continuous waypoints (cell centres), and optionally the task to serve at the
        last one. \e cells and \e times are the plan as computed (for figures, execution order and deviation
        checks); times may be empty when the plan is untimed. */
    struct RobotPlan
    {
        std::vector<Vec2> waypoints;
        std::vector<Cell> cells;
        std::vector<double> times;
        int task{-1};
    };

    /** \brief Where the plans of one plan() call came from: the registered planner that produced them (empty for a
        policy that plans without one), and why a fallback rule fired (empty when none did). */
    struct PlanSource
    {
        std::string planner;
        std::string fallback;
        /** \brief Some robots that needed a new plan did not get one (a planning budget ran out): the episode asks
            again at the next step, so a robot left waiting without a plan is never forgotten. */
        bool unfinished{false};
        /** True when the wall clock stopped this event's planning: its outcome depends on the machine's speed. */
        bool wallClockStop{false};
        /** True when this event's allocation ran to its wall-clock budget (cut short, or over it). */
        bool allocationCut{false};
    };

    /** \brief A policy: decides at replanning events which robot does what and how it gets there. The episode
        loop keeps the truth; the coordinator sees beliefs. */
    class Coordinator
    {
    public:
        virtual ~Coordinator() = default;
        virtual std::string name() const = 0;
        /** \brief Called once before the episode, with the world it runs in. */
        virtual void reset(const World &world) = 0;
        /** \brief One entry per robot: a new plan, or nullopt to keep the current one. A plan whose task is a
            task the robot does not hold claims it (the task must be Open); a robot whose plan drops its task
            releases it. */
        virtual std::vector<std::optional<RobotPlan>> plan(const Snapshot &snapshot) = 0;
        /** \brief For the last plan() call: the planner that produced the plans and the fallback that fired. */
        virtual PlanSource lastPlanSource() const
        {
            return {};
        }
        /** \brief Execution gate: may \e robot move on towards waypoint \e index of its plan now? Policies that
            keep a planned order of entry into regions or cells answer false until the robots planned before it
            have left. */
        virtual bool mayProceed(int robot, std::size_t index, const Snapshot &snapshot)
        {
            (void)robot;
            (void)index;
            (void)snapshot;
            return true;
        }
        /** \brief Does execution keep the robots' beliefs apart (the separation guard, separationAllows() in
            core/Unicycle.h: a translation that would bring a robot's belief within delta_min plus a few standard
            deviations of a neighbour's is held until the beliefs have narrowed)? Policies whose gates keep every
            cell held by one robot answer true: their robots are then at least one cell apart as planned, so the
            guard only waits for uncertainty to shrink. Policies without such gates (robots may meet head on)
            answer false, and their contacts are counted as they are. */
        virtual bool guardsSeparation() const
        {
            return false;
        }
        /** \brief Execution feedback: \e robot has reached waypoint \e index of its current plan (its belief came
            within the waypoint tolerance of it). Called once per waypoint reached, the last one included. */
        virtual void reached(int robot, std::size_t index)
        {
            (void)robot;
            (void)index;
        }
    };
}  // namespace fleet

#endif
