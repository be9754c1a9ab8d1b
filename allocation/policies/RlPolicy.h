#ifndef FLEET_ALLOCATION_POLICIES_RLPOLICY_
#define FLEET_ALLOCATION_POLICIES_RLPOLICY_

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "allocation/qlearning/QLearner.h"
#include "core/Coordinator.h"
#include "core/Episode.h"

namespace fleet
{
    /** \brief Reward terms of the Q-learning baseline beyond +u_j for a task that succeeds inside its window
        (the protocol of docs/rl.md, "Protocol", allows both). Both use only what the greedy baseline also knows. */
    struct RlRewards
    {
        double moveCost{0.1};           ///< subtracted per 4-connected move of the chosen task's A* path
        double infeasiblePenalty{5.0};  ///< subtracted for choosing a task whose slack is already negative
    };

    struct RlSettings
    {
        double epsilon{0.0};  ///< exploration rate: 0 at evaluation (then the policy never draws a random number)
        bool learn{false};    ///< record transitions and update the table (training)
        qlearning::LearningParams learning;
        RlRewards rewards;
    };

    /** \brief One dispatch decision, kept for inspection and tests. */
    struct RlDecision
    {
        int step{0};
        int robot{0};
        std::int64_t state{0};
        int filledSlots{0};  ///< candidates in the state (actions 0..filledSlots-1 take one, topK waits)
        int action{0};
        bool explored{false};    ///< drawn at random rather than the greedy action of the table
        bool knownState{false};  ///< the table had visited the state before
        int task{-1};            ///< the task claimed, -1 for wait
    };

    /** \brief The Q-learning baseline of paper §IV: it learns dispatch, not motion. Whenever a robot is free
        (holds no task and is not serving), it observes its DispatchState (zone, and the top-K unclaimed open
        tasks by travel time with travel, slack and utility buckets) and picks one of those tasks or waits,
        epsilon-greedily from a Q-table shared by all robots (ties to the nearest task). It drives to the task
        along its own grid A* path, uncoordinated, like the greedy baseline. Free robots decide in id order at
        every replanning event, and a task taken by one is not offered to the next. A waiting robot decides
        again at the next event.

        In training mode (settings.learn) each robot's decision is a semi-MDP transition that ends at its next
        decision: reward +u_j when the chosen task succeeded, minus moveCost per path move, minus
        infeasiblePenalty for a task already infeasible when chosen; wait earns 0. The transitions still open
        when the episode ends are closed as terminal by endEpisode(). */
    class RlPolicy : public Coordinator
    {
    public:
        RlPolicy(std::shared_ptr<qlearning::QTable> table, const RlSettings &settings = {});

        std::string name() const override
        {
            return "rl";
        }
        void reset(const World &world) override;
        std::vector<std::optional<RobotPlan>> plan(const Snapshot &snapshot) override;

        /** \brief Training: closes every open transition as terminal, paying the rewards of the final task
            states. Call once after runEpisode(). */
        void endEpisode(const EpisodeResult &result);

        const std::vector<RlDecision> &decisions() const
        {
            return decisions_;
        }
        long long updates() const
        {
            return updates_;
        }
        const qlearning::QTable &table() const
        {
            return *table_;
        }

    private:
        struct OpenTransition
        {
            bool open{false};
            std::int64_t state{0};
            int action{0};
            int task{-1};
            double time{0.0};
            double cost{0.0};  ///< move cost and penalty, known at decision time
        };

        int choose(const qlearning::DispatchState &s, bool &explored);
        /** The reward of robot \e i's open transition given the status of its task. */
        double reward(const OpenTransition &t, TaskStatus status) const;
        void close(int robot, TaskStatus status, std::int64_t next, double now, bool terminal);

        std::shared_ptr<qlearning::QTable> table_;
        RlSettings settings_;
        qlearning::QLearner learner_;
        const World *world_{nullptr};
        std::mt19937_64 rng_;
        std::vector<OpenTransition> open_;
        std::vector<RlDecision> decisions_;
        long long updates_{0};
    };

    /** \brief fleet's data folder (what data/ holds in the repository): $FLEET_DATA_DIR when set; else the
        installed share/fleet found relative to the running executable (bin/../share/fleet, so an installed
        prefix can be moved); else, for an executable inside the build tree, data/ of the source tree it was
        built from; else the configured install folder (CMAKE_INSTALL_FULL_DATADIR/fleet). */
    std::string fleetDataDirectory();

    /** \brief The shipped table: rl/q_table_default.txt in fleetDataDirectory(). */
    std::string defaultRlTablePath();

    /** \brief The `rl` policy for \e world at evaluation (epsilon 0, no learning), with the table named by the
        scenario's `policy: {rl_table: PATH}` (relative to the scenario file's folder) or the default table.
        Throws InputError naming the field or the file when the table cannot be read. */
    std::unique_ptr<Coordinator> makeRlPolicy(const World &world);
}  // namespace fleet

#endif
