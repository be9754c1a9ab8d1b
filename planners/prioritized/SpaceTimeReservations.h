/* fleet: warehouse fleet allocation, planning and simulation. See LICENSE in the repository root. */
/* Author: fleet planner team */

#ifndef FLEET_PLANNERS_PRIORITIZED_SPACETIMERESERVATIONS_
#define FLEET_PLANNERS_PRIORITIZED_SPACETIMERESERVATIONS_

#include <cstddef>
#include <functional>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Cells and moves claimed by the paths planned so far, under the MAPF convention of notes/mapf.md
            §1: a path claims its cell at every step, each move u -> v claims the edge against the swap v -> u,
            and its goal from the arrival on, forever. */
        class SpaceTimeReservations
        {
        public:
            explicit SpaceTimeReservations(const OccupancyGrid &grid);

            /** \brief Claims \e path (one cell per step from t = 0; the last cell is held forever). */
            void reserve(const std::vector<Cell> &path);
            /** \brief True if a robot may be on \e c at step \e t. */
            bool cellFree(const Cell &c, int t) const;
            /** \brief True if the move a -> b between steps t and t + 1 swaps with no claimed move b -> a. */
            bool moveFree(const Cell &a, const Cell &b, int t) const;
            /** \brief Last step at which some claimed path is on \e c while passing (not parked there), or -1. A
                robot may finish on \e c only after it. */
            int lastPassing(const Cell &c) const;
            /** \brief Last step of any claimed path before it parks: after it, the claimed world is static. */
            int lastStep() const
            {
                return lastStep_;
            }

        private:
            long long key(int cell, int t) const
            {
                return static_cast<long long>(t) * cells_ + cell;
            }
            const OccupancyGrid &grid_;
            long long cells_;
            std::unordered_set<long long> vertex_;
            std::unordered_set<long long> edge_;  // key(from, t) * 4 + direction, for the move from -> to at t
            std::unordered_map<int, int> parkedFrom_;
            std::unordered_map<int, int> lastPassing_;
            int lastStep_{0};
        };

        /** \brief Outcome of one space-time search. */
        struct SpaceTimeSearchResult
        {
            std::optional<std::vector<Cell>> path;  ///< one cell per step from t = 0 to the arrival
            std::size_t expanded{0};
            bool stopped{false};  ///< \e stop fired
        };

        /** \brief Space-time A* (Silver, AIIDE 2005) for one robot against \e reservations: moves to a free
            4-neighbour or waits, one step each; f = max(t + BFS distance to the goal, first step the goal may be kept); ties to the later step, then to
            fewer moves. The goal counts only once the robot can stay on it forever (nothing passes later). Steps
            are bounded by reservations.lastStep() + free cells + 1, after which waiting cannot help, so an
            exhausted search proves that no path exists against these reservations. \e stop is polled every 256
            expansions. */
        SpaceTimeSearchResult spaceTimeSearch(const OccupancyGrid &grid, const SpaceTimeReservations &reservations,
                                              const Cell &start, const Cell &goal, const std::vector<int> &distanceToGoal,
                                              const std::function<bool()> &stop);
    }  // namespace planners
}  // namespace fleet

#endif
