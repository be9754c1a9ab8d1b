#ifndef FLEET_BENCH_REPORT_OFFLINEOPTIMUM_
#define FLEET_BENCH_REPORT_OFFLINEOPTIMUM_

#include <cstddef>
#include <optional>

#include "core/World.h"

namespace fleet
{
    /** \brief Largest task count for which the benchmark computes the offline optimum (the subset DP of
        ExactAllocator grows as 3^m). */
    constexpr std::size_t kOfflineOptimumMaxTasks = 12;

    /** \brief The offline optimum of an episode: the largest expected utility (sum of p_j u_j over the tasks
        served on time) any allocation can plan with every task known at t = 0, every robot free at its start
        cell at t = 0, and nominal travel times (world.travel, deterministic). ExactAllocator computes it; empty
        when the episode has more than kOfflineOptimumMaxTasks tasks. It ignores other robots (no waiting for
        each other) and the controller's turns, so executed utility can reach it only through lucky success
        draws. */
    std::optional<double> offlineOptimum(const World &world);
}  // namespace fleet

#endif
