/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/search/AgentConstraints.h"

#include <algorithm>

namespace fleet
{
    namespace planners
    {
        void AgentConstraints::addVertex(int cell, int t)
        {
            vertex_.insert(key(cell, t));
            vertexMask_ |= bit(cell);
            auto it = lastAt_.emplace(cell, t).first;
            it->second = std::max(it->second, t);
            maxTime_ = std::max(maxTime_, t);
        }

        void AgentConstraints::addEdge(int from, int to, int t)
        {
            edge_.insert(edgeKey(from, to, t));
            edgeMask_ |= bit(from);
            maxTime_ = std::max(maxTime_, t + 1);
        }

        void AgentConstraints::requireArrivalAtMost(int t)
        {
            maxArrival_ = std::min(maxArrival_, t);
            maxTime_ = std::max(maxTime_, t);
        }

        void AgentConstraints::addBarrier(int cell, int t)
        {
            auto it = barrier_.emplace(cell, t).first;
            it->second = std::min(it->second, t);
            barrierMask_ |= bit(cell);
            maxTime_ = std::max(maxTime_, t);
        }

        void AgentConstraints::requireArrivalAtLeast(int t)
        {
            minArrival_ = std::max(minArrival_, t);
            maxTime_ = std::max(maxTime_, t);
        }
    }  // namespace planners
}  // namespace fleet
