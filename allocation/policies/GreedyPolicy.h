#ifndef FLEET_ALLOCATION_POLICIES_GREEDYPOLICY_
#define FLEET_ALLOCATION_POLICIES_GREEDYPOLICY_

#include "core/Coordinator.h"

namespace fleet
{
    /** \brief Cell path -> waypoints at the cell centres (eq. 3), dropping the first cell (where the robot
        already is) unless the path is that one cell. */
    RobotPlan planAlongCells(const std::vector<Cell> &cells, int task);

    /** \brief The greedy A* baseline of the paper (§IV-B.1): whenever a robot is free, it claims the unclaimed
        open task nearest to it (4-connected path length on G~, ties by task id) and drives there along its own
        A* path. No feasibility reasoning, no coordination between robots: robots are taken in id order, and a
        task claimed by one robot is not offered to the next. */
    class GreedyPolicy : public Coordinator
    {
    public:
        std::string name() const override
        {
            return "greedy";
        }
        void reset(const World &world) override
        {
            world_ = &world;
        }
        std::vector<std::optional<RobotPlan>> plan(const Snapshot &snapshot) override;

    private:
        const World *world_{nullptr};
    };
}  // namespace fleet

#endif
