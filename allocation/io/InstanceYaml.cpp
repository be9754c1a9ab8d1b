#include "allocation/io/InstanceYaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <map>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "core/TravelTimes.h"
#include "core/io/InputFile.h"
#include "core/io/MapIO.h"
#include "core/io/YamlFields.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            /** Ranges of an instance's numbers (docs/allocation.md, "Ranges"): wide enough for any warehouse, narrow
                enough that no sum of utilities or times overflows. */
            constexpr double kMaxTime = 1e9;     // s: now, ready, release, deadline, duration
            constexpr double kMaxUtility = 1e9;  // per task
            constexpr double kMinSpeed = 1e-3;   // cells per second
            constexpr double kMaxSpeed = 1e3;
            constexpr double kMaxScale = 1e3;  // a travel model's time multiplier

            /** "[x, y]": integer cell coordinates. */
            Cell readCell(const YamlFields &f, const YAML::Node &parent, const std::string &key,
                          const std::string &path)
            {
                const std::vector<int> v = f.integers(f.child(parent, key, path, true), path, 2);
                return {v[0], v[1]};
            }

            /** The ids of one list (robots or tasks) as given: integers, kept, or names (any other scalar), which get
                internal integer ids above every integer id, in the order given. Duplicates (by their text) are
                errors. */
            class IdTable
            {
            public:
                explicit IdTable(std::string kind) : kind_(std::move(kind))
                {
                }
                /** The id of \e node; for a name, 0 until finish() gives it its internal id. */
                int read(const YamlFields &f, const YAML::Node &node, const std::string &path)
                {
                    if (!node.IsScalar())
                        f.fail(node, path,
                               std::string("expected an integer or a name, got ") + (node.IsSequence() ? "a list"
                                                                                     : node.IsMap()    ? "a mapping"
                                                                                                       : "nothing"));
                    const std::string text = f.string(node, path);
                    if (text.empty())
                        f.fail(node, path, "an id must not be empty");
                    if (!byText_.emplace(text, 0).second)
                        f.fail(node, path, "duplicate " + kind_ + " id " + text);
                    const std::size_t position = reads_++;
                    int value = 0;
                    if (node.Tag() != "!" && integerText(text, value))
                    {
                        byText_[text] = value;
                        maxInteger_ = std::max(maxInteger_, value);
                        return value;
                    }
                    names_.push_back(text);
                    positions_.push_back(position);
                    nodes_.push_back(node);
                    paths_.push_back(path);
                    return 0;
                }
                /** Internal ids for the names, written into \e items (in the order read). */
                template <typename T>
                void finish(const YamlFields &f, std::vector<T> &items)
                {
                    for (std::size_t k = 0; k < names_.size(); ++k)
                    {
                        if (maxInteger_ > INT_MAX - 1 - static_cast<int>(names_.size()))
                            f.fail(nodes_[k], paths_[k], "integer ids leave no room for named ids");
                        const int id = maxInteger_ + 1 + static_cast<int>(k);
                        byText_[names_[k]] = id;
                        items[positions_[k]].id = id;
                    }
                }
                /** The internal id of a reference to an id given as \e node, or false. */
                bool find(const YamlFields &f, const YAML::Node &node, const std::string &path, int &id) const
                {
                    const auto it = byText_.find(f.string(node, path));
                    if (it == byText_.end())
                        return false;
                    id = it->second;
                    return true;
                }
                /** The names, by internal id. */
                std::vector<std::pair<int, std::string>> names() const
                {
                    std::vector<std::pair<int, std::string>> out;
                    for (const std::string &n : names_)
                        out.emplace_back(byText_.at(n), n);
                    return out;
                }

            private:
                static bool integerText(const std::string &text, int &value)
                {
                    char *end = nullptr;
                    errno = 0;
                    const long v = std::strtol(text.c_str(), &end, 10);
                    if (end == text.c_str() || *end != '\0' || errno != 0 || v < INT_MIN || v > INT_MAX ||
                        std::isspace(static_cast<unsigned char>(text[0])))
                        return false;
                    value = static_cast<int>(v);
                    return true;
                }
                std::string kind_;
                std::map<std::string, int> byText_;
                std::vector<std::string> names_;
                std::vector<std::size_t> positions_;
                std::vector<YAML::Node> nodes_;
                std::vector<std::string> paths_;
                std::size_t reads_{0};
                int maxInteger_{0};
            };

            std::vector<RobotStart> readRobots(const YamlFields &f, const YAML::Node &root, IdTable &ids)
            {
                const YAML::Node list = f.list(f.child(root, "robots", "robots", true), "robots", true);
                std::vector<RobotStart> robots;
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    const YAML::Node r = list[i];
                    const std::string p = YamlFields::index("robots", i);
                    f.onlyKeys(r, p, {"id", "start", "ready"});
                    RobotStart s;
                    s.id = ids.read(f, f.child(r, "id", p + ".id", true), p + ".id");
                    s.cell = readCell(f, r, "start", p + ".start");
                    s.ready = f.number(r, "ready", p + ".ready", 0.0, -kMaxTime, kMaxTime);
                    robots.push_back(s);
                }
                return robots;
            }

            std::vector<Task> readTasks(const YamlFields &f, const YAML::Node &root, bool needLocation,
                                        std::vector<double> &failureDurations, IdTable &ids)
            {
                const YAML::Node list = f.list(f.child(root, "tasks", "tasks", true), "tasks");
                std::vector<Task> tasks;
                for (std::size_t j = 0; j < list.size(); ++j)
                {
                    const YAML::Node n = list[j];
                    const std::string p = YamlFields::index("tasks", j);
                    f.onlyKeys(n, p,
                               {"id", "location", "release", "deadline", "duration", "utility", "success",
                                "failure_duration"});
                    auto required = [&](const char *key, double lo, double hi)
                    { return f.number(f.child(n, key, p + "." + key, true), p + "." + key, lo, hi); };
                    Task t;
                    t.id = ids.read(f, f.child(n, "id", p + ".id", true), p + ".id");
                    if (needLocation || n["location"].IsDefined())
                        t.cell = readCell(f, n, "location", p + ".location");
                    t.release = required("release", -kMaxTime, kMaxTime);
                    t.deadline = required("deadline", -kMaxTime, kMaxTime);
                    t.duration = required("duration", 0.0, kMaxTime);
                    t.utility = required("utility", 0.0, kMaxUtility);
                    t.success = f.number(n, "success", p + ".success", 1.0, 0.0, 1.0);
                    if (t.deadline < t.release)
                        f.fail(n["deadline"], p + ".deadline", "deadline before release");
                    failureDurations.push_back(
                        f.number(n, "failure_duration", p + ".failure_duration", t.duration, 0.0, t.duration));
                    tasks.push_back(t);
                }
                return tasks;
            }

            TravelModel readModel(const YamlFields &f, const YAML::Node &u, const std::string &path)
            {
                f.onlyKeys(u, path, {"model", "outcomes"});
                const YAML::Node outcomes = f.child(u, "outcomes", path + ".outcomes", false);
                if (f.choice(f.child(u, "model", path + ".model", true), path + ".model",
                             {"deterministic", "discrete"}) == 0)
                {
                    if (outcomes.IsDefined())
                        f.fail(outcomes, path + ".outcomes", "not used by the deterministic model");
                    return TravelModel::deterministic();
                }
                const YAML::Node list =
                    f.list(f.child(u, "outcomes", path + ".outcomes", true), path + ".outcomes", true);
                std::vector<TravelOutcome> parsed;
                for (std::size_t k = 0; k < list.size(); ++k)
                {
                    const std::string p = YamlFields::index(path + ".outcomes", k);
                    f.onlyKeys(list[k], p, {"probability", "scale"});
                    parsed.push_back(
                        {f.number(f.child(list[k], "probability", p + ".probability", true), p + ".probability", 0.0,
                                  1.0, true),
                         f.number(f.child(list[k], "scale", p + ".scale", true), p + ".scale", 0.0, kMaxScale, true)});
                }
                try
                {
                    return TravelModel::discrete(parsed);
                }
                catch (const InputError &e)
                {
                    // The model's own message is "field: problem"; the problem is reported at the list.
                    const std::string what = e.what();
                    const auto colon = what.find(": ");
                    f.fail(list, path + ".outcomes", colon == std::string::npos ? what : what.substr(colon + 2));
                }
            }

            /** Largest instance file read (bytes): far above any real instance, small enough to refuse an endless
                device at once. */
            /** An id for the YAML writer: the integer, or the name double-quoted. */
            std::string idYaml(const std::string &name, bool named)
            {
                if (!named)
                    return name;
                YAML::Emitter e;
                e << YAML::DoubleQuoted << name;
                return e.c_str();
            }

            /** A number that reads back bit for bit; infinity as YAML's .inf. */
            std::string numberYaml(double v)
            {
                if (std::isinf(v))
                    return v > 0 ? ".inf" : "-.inf";
                std::ostringstream out;
                out.precision(17);
                out << v;
                return out.str();
            }

            std::string resolve(const std::string &baseDir, const std::string &path)
            {
                if (path.empty() || path[0] == '/' || baseDir.empty())
                    return path;
                return baseDir + "/" + path;
            }
        }  // namespace

        AllocationProblem parseInstance(const std::string &text, const std::string &name, const std::string &baseDir)
        {
            const YamlFields f(name);
            const YAML::Node root = loadYaml(text, name, true);
            f.onlyKeys(root, "", {"now", "robots", "tasks", "travel", "uncertainty", "success_overrides"});
            const double now = f.number(root, "now", "now", 0.0, -kMaxTime, kMaxTime);
            const YAML::Node travel = f.child(root, "travel", "travel", false);
            if (!travel.IsDefined() || travel.IsNull())
                f.fail(root, "travel", "missing (map + speed, or robot_to_task + task_to_task)");
            f.onlyKeys(travel, "travel", {"map", "speed", "robot_to_task", "task_to_task"});
            const bool fromMap = travel["map"].IsDefined();
            IdTable robotIds("robot"), taskIds("task");
            std::vector<RobotStart> robots = readRobots(f, root, robotIds);
            robotIds.finish(f, robots);
            std::vector<double> failureDurations;
            std::vector<Task> tasks = readTasks(f, root, fromMap, failureDurations, taskIds);
            taskIds.finish(f, tasks);
            const YAML::Node uncertainty = f.child(root, "uncertainty", "uncertainty", false);
            TravelModel model =
                uncertainty.IsDefined() ? readModel(f, uncertainty, "uncertainty") : TravelModel::deterministic();

            auto build = [&]() -> AllocationProblem
            {
                if (fromMap)
                {
                    if (travel["robot_to_task"].IsDefined() || travel["task_to_task"].IsDefined())
                        f.fail(travel, "travel", "give either map + speed or the two matrices, not both");
                    const double speed =
                        f.number(f.child(travel, "speed", "travel.speed", true), "travel.speed", kMinSpeed, kMaxSpeed);
                    const OccupancyGrid grid = readMap(resolve(baseDir, f.string(travel["map"], "travel.map")));
                    for (std::size_t i = 0; i < robots.size(); ++i)
                        if (grid.blocked(robots[i].cell))
                            f.fail(root["robots"][i]["start"], YamlFields::index("robots", i) + ".start",
                                   "outside the map or on an obstacle");
                    for (std::size_t j = 0; j < tasks.size(); ++j)
                        if (grid.blocked(tasks[j].cell))
                            f.fail(root["tasks"][j]["location"], YamlFields::index("tasks", j) + ".location",
                                   "outside the map or on an obstacle");
                    const TravelTimes times(grid, speed);
                    return AllocationProblem::fromTravelTimes(robots, tasks, times, model, now);
                }
                if (!travel["robot_to_task"].IsDefined() || !travel["task_to_task"].IsDefined())
                    f.fail(travel, "travel", "needs map + speed, or both robot_to_task and task_to_task");
                // Travel-time matrices: one row per robot (task), one non-negative entry per task.
                auto matrix = [&](const std::string &key, std::size_t rows, std::size_t cols)
                {
                    const std::string p = "travel." + key;
                    const YAML::Node n = f.list(travel[key], p);
                    if (n.size() != rows)
                        f.fail(n, p, "expected " + std::to_string(rows) + " rows, got " + std::to_string(n.size()));
                    std::vector<std::vector<double>> out;
                    for (std::size_t r = 0; r < rows; ++r)
                        out.push_back(f.numbers(n[r], YamlFields::index(p, r), cols, 0.0, kMaxTime));
                    return out;
                };
                auto rt = matrix("robot_to_task", robots.size(), tasks.size());
                auto tt = matrix("task_to_task", tasks.size(), tasks.size());
                return AllocationProblem(robots, tasks, std::move(rt), std::move(tt), model, now);
            };
            AllocationProblem problem = build();
            for (const auto &name : robotIds.names())
                problem.setRobotName(static_cast<std::size_t>(problem.robotIndex(name.first)), name.second);
            for (const auto &name : taskIds.names())
                problem.setTaskName(static_cast<std::size_t>(problem.taskIndex(name.first)), name.second);
            for (std::size_t j = 0; j < tasks.size(); ++j)
                problem.setFailureDuration(static_cast<std::size_t>(problem.taskIndex(tasks[j].id)),
                                           failureDurations[j]);
            const YAML::Node overrides = f.child(root, "success_overrides", "success_overrides", false);
            if (overrides.IsDefined())
            {
                f.list(overrides, "success_overrides");
                for (std::size_t k = 0; k < overrides.size(); ++k)
                {
                    const YAML::Node o = overrides[k];
                    const std::string p = YamlFields::index("success_overrides", k);
                    f.onlyKeys(o, p, {"robot", "task", "success"});
                    int robotId = 0, taskId = 0;
                    if (!robotIds.find(f, f.child(o, "robot", p + ".robot", true), p + ".robot", robotId))
                        f.fail(o["robot"], p + ".robot", "unknown robot id");
                    if (!taskIds.find(f, f.child(o, "task", p + ".task", true), p + ".task", taskId))
                        f.fail(o["task"], p + ".task", "unknown task id");
                    const int ri = problem.robotIndex(robotId), ti = problem.taskIndex(taskId);
                    const double success =
                        f.number(f.child(o, "success", p + ".success", true), p + ".success", 0.0, 1.0);
                    problem.setSuccess(static_cast<std::size_t>(ri), static_cast<std::size_t>(ti), success);
                }
            }
            return problem;
        }

        AllocationProblem readInstance(const std::string &path)
        {
            const auto slash = path.find_last_of('/');
            return parseInstance(readInputFile(path, "instance file"), path,
                                 slash == std::string::npos ? "." : path.substr(0, slash));
        }

        std::string writeInstance(const AllocationProblem &problem, const std::string &map, double speed)
        {
            std::ostringstream out;
            out.precision(17);
            auto cell = [&](const Cell &c) { out << "[" << c.x << ", " << c.y << "]"; };
            auto row = [&](std::size_t count, const std::function<double(std::size_t)> &entry)
            {
                out << "[";
                for (std::size_t k = 0; k < count; ++k)
                    out << (k ? ", " : "") << numberYaml(entry(k));
                out << "]\n";
            };
            out << "now: " << problem.now() << "\nrobots:\n";
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
            {
                const RobotStart &r = problem.robot(i);
                out << "  - {id: " << idYaml(problem.robotName(i), problem.robotNamed(i)) << ", start: ";
                cell(r.cell);
                out << ", ready: " << r.ready << "}\n";
            }
            out << "tasks:" << (problem.taskCount() == 0 ? " []" : "") << "\n";
            for (std::size_t j = 0; j < problem.taskCount(); ++j)
            {
                const Task &t = problem.task(j);
                out << "  - {id: " << idYaml(problem.taskName(j), problem.taskNamed(j)) << ", location: ";
                cell(t.cell);
                out << ", release: " << t.release << ", deadline: " << t.deadline << ", duration: " << t.duration
                    << ", utility: " << t.utility << ", success: " << t.success
                    << ", failure_duration: " << problem.failureDuration(j) << "}\n";
            }
            if (!map.empty())
            {
                YAML::Emitter e;
                e << YAML::DoubleQuoted << map;
                out << "travel: {map: " << e.c_str() << ", speed: " << speed << "}\n";
            }
            else
            {
                out << "travel:\n  robot_to_task:\n";
                for (std::size_t i = 0; i < problem.robotCount(); ++i)
                {
                    out << "    - ";
                    row(problem.taskCount(), [&](std::size_t j) { return problem.robotToTask(i, j); });
                }
                out << "  task_to_task:" << (problem.taskCount() == 0 ? " []" : "") << "\n";
                for (std::size_t a = 0; a < problem.taskCount(); ++a)
                {
                    out << "    - ";
                    row(problem.taskCount(), [&](std::size_t b) { return problem.taskToTask(a, b); });
                }
            }
            if (!problem.model().isDeterministic())
            {
                out << "uncertainty:\n  model: discrete\n  outcomes:\n";
                for (const TravelOutcome &o : problem.model().outcomes())
                    out << "    - {probability: " << o.probability << ", scale: " << o.scale << "}\n";
            }
            if (problem.hasRobotSpecificSuccess())
            {
                out << "success_overrides:\n";
                for (std::size_t i = 0; i < problem.robotCount(); ++i)
                    for (std::size_t j = 0; j < problem.taskCount(); ++j)
                        if (problem.success(i, j) != problem.task(j).success)
                            out << "  - {robot: " << idYaml(problem.robotName(i), problem.robotNamed(i))
                                << ", task: " << idYaml(problem.taskName(j), problem.taskNamed(j))
                                << ", success: " << problem.success(i, j) << "}\n";
            }
            return out.str();
        }

        TravelModel readTravelModel(const YAML::Node &node, const std::string &file, const std::string &field)
        {
            return readModel(YamlFields(file), node, field);
        }
    }  // namespace allocation
}  // namespace fleet
