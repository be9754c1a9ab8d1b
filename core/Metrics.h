#ifndef FLEET_CORE_METRICS_
#define FLEET_CORE_METRICS_

namespace fleet
{
    /** \brief The evaluation metrics of §III-J, plus what a benchmark needs to interpret them. */
    struct EpisodeMetrics
    {
        int tasksCompleted{0};           ///< C = |T_succ|
        double totalUtility{0.0};        ///< U_tot = sum of u_j over T_succ
        double distance{0.0};            ///< D = sum_i integral |v_i| dt over the executed (not reverted) motion
        int collisionEvents{0};          ///< robot pairs entering separation < delta_min (one per contact)
        int collisionSteps{0};           ///< the paper's count |{(i, j, t) : |p_i - p_j| < delta_min}|
        int obstacleHits{0};             ///< steps a robot's footprint hit an obstacle and was reverted
        int separationHolds{0};          ///< robot-steps whose translation the separation guard held
        int recentres{0};                ///< returns to a segment's line before passing a shelf (Episode.cpp)
        double utilityPerDistance{0.0};  ///< eta_d = U_tot / D (0 when D = 0)
        double utilityPerStep{0.0};      ///< eta_s = U_tot / steps
        int steps{0};                    ///< steps simulated
        int finishStep{-1};              ///< step at which the last task was resolved (-1: not all were)
        int deadlineMisses{0};           ///< tasks that expired: nobody finished them inside the window
        int tasksFailed{0};              ///< services inside the window whose success draw failed
        double planningTime{0.0};        ///< wall-clock seconds spent in the coordinator
        int replans{0};                  ///< replanning events
        int plannerFallbacks{0};         ///< replanning events at which a fallback rule fired (ReplanEvent::fallback)
        int budgetWallOverruns{0};       ///< replanning events the wall clock stopped (PlanSource::wallClockStop)
        int allocationBudgetCuts{0};     ///< replanning events whose allocation ran to its budget (allocationCut)
        double positionRmse{0.0};        ///< RMS of |belief mean - true position| over robots and steps
        double headingRmse{0.0};         ///< RMS of the wrapped heading error
        double meanNees{0.0};            ///< mean of e' P^-1 e over robots and steps (NaN when P is not invertible)

        // Lifelong figures: throughput over the simulated time, what is left open, per-event planning time.
        double throughputPerMinute{0.0};  ///< tasks completed per simulated minute (steps x dt)
        double utilityPerMinute{0.0};     ///< U_tot per simulated minute
        int openTasksAtEnd{0};            ///< tasks released (revealed) but not resolved at the last step
        double planningTimeMean{0.0};     ///< wall-clock seconds of one replanning event, mean over the events
        double planningTimeP95{0.0};      ///< 95th percentile (nearest rank) of the per-event seconds
        double planningTimeMax{0.0};      ///< slowest replanning event (s)
        double realtimeFactor{0.0};       ///< simulated seconds per wall-clock second of the whole episode
    };
}  // namespace fleet

#endif
