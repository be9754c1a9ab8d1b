/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LACAM_PIBT_
#define FLEET_PLANNERS_LACAM_PIBT_

#include <cstdint>
#include <vector>

#include "planners/mapf/MapfInstance.h"

namespace fleet
{
    namespace planners
    {
        /** \brief A small, fast generator (splitmix64): the same seed gives the same sequence on every platform. */
        class SplitMix64
        {
        public:
            explicit SplitMix64(std::uint64_t seed) : state_(seed)
            {
            }
            std::uint64_t operator()()
            {
                std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
                z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
                z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
                return z ^ (z >> 31);
            }

        private:
            std::uint64_t state_;
        };

        class Guides;

        /** \brief One agent fixed to one cell in the next configuration (a LaCAM low-level constraint). */
        struct CellConstraint
        {
            int agent;
            int cell;
        };

        /** \brief Priority Inheritance with Backtracking as a one-step configuration generator (Okumura, Machida,
            Défago, Tamura, "Priority Inheritance with Backtracking for Iterative Multi-agent Path Finding", AIJ
            2022), extended as LaCAM uses it: some agents are fixed to given cells first, and PIBT moves the rest.
            Agents are visited in the given priority order; each tries its cells (current cell and 4-neighbours)
            by BFS distance to its goal, ties broken in favour of cells no agent holds now, then by the random
            generator; an agent that takes a cell occupied
            by an agent that has not moved yet makes that agent move first (priority inheritance), and tries its
            next cell when that agent cannot move (backtracking). The result has no vertex and no swap conflict,
            or the call fails (the constraints cannot be met, or an agent stuck in place collides with a fixed
            one).

            With the swap technique on (Okumura, IJCAI 2023, the configuration generator of LaCAM*), an agent whose
            preferred cell holds an agent that must get past it (in a corridor without room to step aside before
            the first agent's goal) and that has room behind it, moves away instead and pulls the other agent
            into its cell, so the two can exchange order at the next branching cell; plain PIBT would push the
            other agent ahead of it indefinitely. With dodging on, an agent pushed by another prefers, before its
            own distance, cells that are not closer to the pusher's goal than the pusher is (cells off the pusher's
            way), so that it steps aside instead of being driven ahead of the pusher. */
        class Pibt
        {
        public:
            Pibt(const MapfInstance &instance, bool swap, bool dodge);

            /** \brief Fills \e to (one cell per agent) from \e from. \e order: agents, highest priority first;
                \e fixed: constraints applied first. False when no valid configuration came out. */
            bool next(const std::vector<int> &from, const std::vector<int> &order,
                      const std::vector<CellConstraint> &fixed, SplitMix64 &rng, std::vector<int> &to);
            /** \brief Guide paths (next(agent, cell): the preferred cell among those equally near the goal, -1: none);
                nullptr: none. The object must outlive the calls. */
            void setGuides(const Guides *guides)
            {
                guides_ = guides;
            }

        private:
            bool move(int agent, int pusher, SplitMix64 &rng);
            bool valid() const;
            /** The agent on \e cell that \e agent should swap with (pull instead of push), or -1. */
            int swapPartner(int agent, int cell) const;
            /** Pushing \e puller ahead from \e pusherCell along a corridor, does it reach no cell where it could
                step aside before \e pusher stops wanting to go on, and does \e puller want to go the other way? */
            bool swapRequired(int pusher, int puller, int pusherCell, int pullerCell) const;
            /** Walking back from \e pullerCell away from \e pusherCell, is there a branching cell (room to swap)? */
            bool swapPossible(int pusherCell, int pullerCell) const;

            const MapfInstance &instance_;
            bool swap_;
            bool dodge_;
            const Guides *guides_{nullptr};
            const std::vector<int> *from_{nullptr};
            std::vector<int> *to_{nullptr};
            std::vector<int> occupiedNow_;              ///< cell -> agent there in \e from, -1
            std::vector<int> occupiedNext_;             ///< cell -> agent that took it in \e to, -1
            mutable std::vector<std::uint32_t> stamp_;  ///< cell -> mark, for the final vertex check
            mutable std::uint32_t round_{0};
        };
    }  // namespace planners
}  // namespace fleet

#endif
