#include "allocation/policies/RlPolicy.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "allocation/policies/GreedyPolicy.h"
#include "allocation/policies/Policy.h"
#include "core/Error.h"
#include "core/Random.h"
#include "planners/search/GridSearch.h"

namespace fleet
{
    RlPolicy::RlPolicy(std::shared_ptr<qlearning::QTable> table, const RlSettings &settings)
        : table_(std::move(table)), settings_(settings), learner_(settings.learning)
    {
        if (!table_)
            throw std::invalid_argument("RlPolicy: no Q-table");
    }

    void RlPolicy::reset(const World &world)
    {
        world_ = &world;
        rng_ = makeRng(world.seed, RandomStream::Policy);
        open_.assign(static_cast<std::size_t>(world.robotCount()), OpenTransition{});
        decisions_.clear();
    }

    int RlPolicy::choose(const qlearning::DispatchState &s, bool &explored)
    {
        const auto &e = table_->encoding();
        explored = false;
        // With epsilon 0 no random number is drawn at all: evaluation is the table's greedy action.
        if (settings_.epsilon > 0.0 && uniform(rng_, 0.0, 1.0) < settings_.epsilon)
        {
            explored = true;
            const int filled = static_cast<int>(s.slots.size());
            const int pick = uniformInt(rng_, 0, filled);  // filled slots, then wait
            return pick == filled ? e.waitAction() : pick;
        }
        return table_->greedyAction(s.index);
    }

    double RlPolicy::reward(const OpenTransition &t, TaskStatus status) const
    {
        double r = -t.cost;
        if (t.task >= 0 && status == TaskStatus::Succeeded)
            r += world_->tasks[static_cast<std::size_t>(t.task)].utility;
        return r;
    }

    void RlPolicy::close(int robot, TaskStatus status, std::int64_t next, double now, bool terminal)
    {
        OpenTransition &t = open_[static_cast<std::size_t>(robot)];
        if (!t.open)
            return;
        qlearning::Transition tr;
        tr.state = t.state;
        tr.action = t.action;
        tr.reward = reward(t, status);
        tr.next = next;
        tr.elapsed = now - t.time;
        tr.terminal = terminal;
        learner_.update(*table_, tr);
        ++updates_;
        t.open = false;
    }

    std::vector<std::optional<RobotPlan>> RlPolicy::plan(const Snapshot &snap)
    {
        const auto &enc = table_->encoding();
        std::vector<std::optional<RobotPlan>> out(snap.robots.size());
        std::vector<bool> available(snap.tasks.size(), false);
        for (std::size_t j = 0; j < snap.tasks.size(); ++j)
            available[j] = snap.tasks[j] == TaskStatus::Open;
        for (std::size_t i = 0; i < snap.robots.size(); ++i)
        {
            const RobotView &r = snap.robots[i];
            if (r.task >= 0 || r.activity == RobotActivity::Serving)
                continue;  // busy: its transition stays open until it is free again
            const Cell here = nearestFreeCell(world_->planning, {r.belief.mean.x(), r.belief.mean.y()});
            const qlearning::DispatchState s = qlearning::observe(enc, *world_, here, snap.time, available);
            OpenTransition &prev = open_[i];
            if (settings_.learn && prev.open)
                close(static_cast<int>(i),
                      prev.task >= 0 ? snap.tasks[static_cast<std::size_t>(prev.task)] : TaskStatus::Open, s.index,
                      snap.time, false);

            RlDecision d;
            d.step = snap.step;
            d.robot = static_cast<int>(i);
            d.state = s.index;
            d.filledSlots = static_cast<int>(s.slots.size());
            d.knownState = table_->visits(s.index) > 0;
            d.action = choose(s, d.explored);

            OpenTransition next;
            next.open = settings_.learn;
            next.state = s.index;
            next.action = d.action;
            next.time = snap.time;
            if (d.action != enc.waitAction())
            {
                const qlearning::TaskFeatures &f = s.slots[static_cast<std::size_t>(d.action)];
                auto path =
                    planners::gridAStar(world_->planning, here, world_->tasks[static_cast<std::size_t>(f.task)].cell);
                if (path)  // always, since observe() kept only reachable tasks
                {
                    d.task = f.task;
                    available[static_cast<std::size_t>(f.task)] = false;
                    out[i] = planAlongCells(*path, f.task);
                    next.task = f.task;
                    next.cost = settings_.rewards.moveCost * static_cast<double>(path->size() - 1) +
                                (f.slack < 0.0 ? settings_.rewards.infeasiblePenalty : 0.0);
                }
            }
            prev = next;
            decisions_.push_back(d);
        }
        return out;
    }

    void RlPolicy::endEpisode(const EpisodeResult &result)
    {
        if (!settings_.learn || !world_)
            return;
        for (std::size_t i = 0; i < open_.size(); ++i)
        {
            const OpenTransition &t = open_[i];
            if (!t.open)
                continue;
            const TaskStatus status =
                t.task >= 0 ? result.taskStatus[static_cast<std::size_t>(t.task)] : TaskStatus::Open;
            close(static_cast<int>(i), status, 0, t.time, true);
        }
    }

    namespace
    {
        /** The folder of the running executable ("" when /proc/self/exe cannot be read). */
        std::filesystem::path executableFolder()
        {
            std::error_code ec;
            const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
            return ec ? std::filesystem::path() : exe.parent_path();
        }

        bool inside(const std::filesystem::path &path, const std::filesystem::path &folder)
        {
            std::error_code ec;
            const std::filesystem::path f = std::filesystem::weakly_canonical(folder, ec);
            if (ec || path.empty())
                return false;
            const auto mismatch = std::mismatch(f.begin(), f.end(), path.begin(), path.end());
            return mismatch.first == f.end();
        }
    }  // namespace

    std::string fleetDataDirectory()
    {
        if (const char *dir = std::getenv("FLEET_DATA_DIR"); dir && *dir)
            return dir;
        // allocation/CMakeLists.txt defines where the data is: relative to an installed binary, in the source
        // tree of a build tree, and the configured install folder.
        const std::filesystem::path exe = executableFolder();
        if (!exe.empty())
        {
            const std::filesystem::path relative = exe / FLEET_BINDIR_TO_DATADIR;
            std::error_code ec;
            if (std::filesystem::is_directory(relative, ec))
                return relative.lexically_normal().string();
            if (inside(exe, FLEET_BUILD_DIR))
                return std::string(FLEET_SOURCE_DIR) + "/data";
        }
        return FLEET_INSTALL_DATADIR;
    }

    std::string defaultRlTablePath()
    {
        return fleetDataDirectory() + "/rl/q_table_default.txt";
    }

    std::unique_ptr<Coordinator> makeRlPolicy(const World &world)
    {
        std::string path = defaultRlTablePath();
        const YAML::Node &section = world.scenario.policy;
        if (section && section.IsMap() && section["rl_table"])
        {
            const YAML::Node n = section["rl_table"];
            const std::string where =
                world.scenario.source + ":" + std::to_string(n.Mark().line + 1) + ": policy.rl_table";
            if (!n.IsScalar() || n.Scalar().empty())
                throw InputError(where, "must be the path of a Q-table file");
            path = n.Scalar();
            const std::string &src = world.scenario.source;
            const auto slash = src.find_last_of('/');
            if (path[0] != '/' && slash != std::string::npos)
                path = src.substr(0, slash) + "/" + path;
        }
        auto table = std::make_shared<qlearning::QTable>(qlearning::QTable::load(path));
        return std::make_unique<RlPolicy>(table, RlSettings{});
    }

    FLEET_REGISTER_POLICY(rl, (PolicyInfo{"rl",
                                          "Q-learning dispatch baseline: a shared Q-table picks a task or waits, "
                                          "uncoordinated A* (§IV)",
                                          {},
                                          {},
                                          [](const World &w, const PolicyOptions &) { return makeRlPolicy(w); }}));
}  // namespace fleet
