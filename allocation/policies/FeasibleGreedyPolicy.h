#ifndef FLEET_ALLOCATION_POLICIES_FEASIBLEGREEDYPOLICY_
#define FLEET_ALLOCATION_POLICIES_FEASIBLEGREEDYPOLICY_

#include "core/Coordinator.h"

namespace fleet
{
    /** \brief A stronger greedy rule than the paper's (GreedyPolicy): at every replanning event, among all pairs
        of a free robot and an open task that the robot can still serve in time, the pair with the shortest path
        (4-connected moves on G~; ties by robot id, then task id) is assigned first, then the next shortest pair
        among the robots and tasks left, and so on. A task is feasible for a robot when, travelling at the
        scenario's nominal speed from the cell of its belief, it can start no earlier than the release and finish
        the service by the deadline. Claims are shared: an assigned task is taken for every robot, held tasks
        stay with their holders, and a robot with no feasible task stays where it is. Each robot drives its own
        A* path; there is no path coordination between robots. */
    class FeasibleGreedyPolicy : public Coordinator
    {
    public:
        std::string name() const override
        {
            return "greedy-feasible";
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
