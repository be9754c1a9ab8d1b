/* fleet: warehouse fleet allocation, planning and simulation. */

#ifndef FLEET_PLANNERS_LACAM_GUIDE_
#define FLEET_PLANNERS_LACAM_GUIDE_

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "planners/lacam/Pibt.h"
#include "planners/mapf/MapfInstance.h"

namespace fleet
{
    namespace planners
    {
        /** \brief Guide paths that spread the agents over the map before PIBT runs, in the spirit of the space
            utilization optimization of LaCAM3 (Okumura, "Engineering LaCAM*: Towards Real-Time, Large-Scale, and
            Near-Optimal Multi-Agent Pathfinding", AAMAS 2024): each agent gets a shortest path (no waits) that
            meets the fewest other guide paths at the same cell and step, chosen by dynamic programming over the
            cells of its shortest paths, agent after agent, for \e rounds rounds (each round replans every agent
            against all the others' current guide paths). PIBT then prefers, among the cells equally near the
            goal, the guide path's next cell. */
        class Guides
        {
        public:
            /** \brief Guide paths for every agent of \e instance; ties between equally good paths go by \e rng.
                Stops early (keeping the paths of the agents done so far) when \e stop fires; stopped() then says
                so. */
            Guides(const MapfInstance &instance, int rounds, SplitMix64 &rng, const std::function<bool()> &stop);

            /** \brief The cell after \e cell on \e agent's guide path, or -1 (not on it, or the goal). */
            int next(int agent, int cell) const
            {
                const auto it = next_.find(key(agent, cell));
                return it == next_.end() ? -1 : it->second;
            }
            /** \brief The guide path of \e agent (empty when stopped before it was planned). */
            const CellPath &path(int agent) const
            {
                return paths_[static_cast<std::size_t>(agent)];
            }
            /** \brief Pairs of guide paths on one cell at one step, each pair counted once. */
            long collisions() const;
            bool stopped() const
            {
                return stopped_;
            }

        private:
            static std::uint64_t key(int a, int b)
            {
                return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
                       static_cast<std::uint32_t>(b);
            }
            void plan(std::size_t agent, SplitMix64 &rng);
            void count(const CellPath &p, int delta);

            const MapfInstance &instance_;
            std::vector<CellPath> paths_;
            std::unordered_map<std::uint64_t, int> use_;   ///< (step, cell) -> guide paths there
            std::unordered_map<std::uint64_t, int> next_;  ///< (agent, cell) -> next cell
            std::vector<long> cost_;                       ///< per cell: collisions of the best path so far
            std::vector<int> parent_;                      ///< per cell: previous cell on that path
            std::vector<std::uint32_t> stamp_;
            std::uint32_t generation_{0};
            bool stopped_{false};
        };
    }  // namespace planners
}  // namespace fleet

#endif
