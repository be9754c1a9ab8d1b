#ifndef FLEET_CORE_EPISODE_
#define FLEET_CORE_EPISODE_

#include <functional>
#include <string>
#include <vector>

#include "core/Coordinator.h"
#include "core/Localizer.h"
#include "core/Metrics.h"
#include "core/World.h"

namespace fleet
{
    /** \brief One robot at one step, for the per-step trace. */
    struct TraceRow
    {
        int step{0};
        double time{0.0};
        int robot{0};
        Pose truth;       ///< true pose after the step
        Control command;  ///< commanded (v, omega), before actuation noise
        Belief belief;    ///< belief after the step
        RobotActivity activity{RobotActivity::Idle};
        int task{-1};
        bool reverted{false};    ///< the step's translation hit an obstacle and was reverted (an obstacle contact)
        std::vector<Vec2> scan;  ///< LiDAR end points of the step (only with EpisodeOptions::traceScans)
    };

    struct EpisodeOptions
    {
        /** \brief Each robot's localizer; empty: steer by the true pose (TruthLocalizer). */
        LocalizerFactory localizer;
        /** \brief Called for every robot at every step (may be empty). */
        std::function<void(const TraceRow &)> trace;
        /** \brief Fill TraceRow::scan with the step's LiDAR end points (costs a copy per robot per step). */
        bool traceScans{false};
        /** \brief Distance from the current plan segment beyond which a Deviation event is raised (cells). */
        double deviationTolerance{1.5};
        /** \brief Seconds a robot may wait at an execution gate before a Blocked event is raised. */
        double gateTimeout{10.0};
        /** \brief Keep true trajectories and issued plans in the result (for figures). */
        bool record{true};
    };

    /** \brief One replanning event: when, why, the wall-clock seconds the coordinator's plan() took, and where the
        plans came from (Coordinator::lastPlanSource()). */
    struct ReplanEvent
    {
        int step{0};
        ReplanReason reason{ReplanReason::Start};
        double planningSeconds{0.0};  ///< wall clock: the only field that is not reproducible
        std::string planner;          ///< the planner that produced the plans (empty: the policy names none)
        std::string fallback;         ///< why a fallback rule fired (empty: none did)
    };

    /** \brief "start", "task_resolved", "task_released", "deviation", "blocked", "unfinished". */
    const char *toString(ReplanReason reason);

    struct EpisodeResult
    {
        EpisodeMetrics metrics;
        std::vector<TaskStatus> taskStatus;           ///< final status per World::tasks index
        std::vector<int> servedBy;                    ///< robot that served each task, or -1
        std::vector<std::vector<Pose>> trajectories;  ///< true pose per robot per step (record)
        std::vector<std::vector<RobotPlan>> plans;    ///< every plan issued per robot (record)
        std::vector<std::vector<int>> planSteps;      ///< the step at which each of those plans was issued
        std::vector<Belief> finalBeliefs;
        std::vector<std::vector<Vec2>> finalScans;  ///< last LiDAR end points per robot
        std::vector<ReplanEvent> replanEvents;      ///< every replanning event, in order
    };

    /** \brief Runs one episode (§III-F, §III-J): at every replanning event the coordinator plans from the robots'
        beliefs; every step each robot's controller steers by its belief towards its next waypoint, the true
        unicycle moves with actuation noise, a footprint that hits an obstacle (FCL) reverts to the previous
        pose, the localizer updates the belief, and robot-robot separations below delta_min are counted. Tasks
        are served inside their windows and succeed with their probability. Ends when every task is resolved
        or at max steps. Deterministic for the world's seed. */
    EpisodeResult runEpisode(const World &world, Coordinator &coordinator, const EpisodeOptions &options = {});

    const char *toString(TaskStatus s);
    const char *toString(RobotActivity a);
}  // namespace fleet

#endif
