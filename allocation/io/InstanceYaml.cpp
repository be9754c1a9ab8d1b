#include "allocation/io/InstanceYaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/Error.h"
#include "core/TravelTimes.h"
#include "core/io/MapIO.h"

namespace fleet
{
    namespace allocation
    {
        namespace
        {
            /** Reads fields of one YAML file, naming file, line and field in every error. */
            class Reader
            {
            public:
                explicit Reader(std::string name) : name_(std::move(name))
                {
                }

                [[noreturn]] void fail(const YAML::Node &node, const std::string &field, const std::string &what) const
                {
                    std::string where = name_;
                    if (node.IsDefined() && node.Mark().line >= 0)
                        where += ":" + std::to_string(node.Mark().line + 1);
                    throw InputError(where, field + ": " + what);
                }

                void onlyKeys(const YAML::Node &map, const std::string &field, const std::set<std::string> &keys) const
                {
                    if (!map.IsMap())
                        fail(map, field, "expected a mapping");
                    for (const auto &kv : map)
                    {
                        const std::string key = kv.first.as<std::string>();
                        if (!keys.count(key))
                            fail(kv.first, field + "." + key, "unknown key");
                    }
                }

                double number(const YAML::Node &parent, const std::string &key, const std::string &field) const
                {
                    const YAML::Node n = parent[key];
                    if (!n.IsDefined())
                        fail(parent, field + "." + key, "missing");
                    return scalar(n, field + "." + key);
                }

                double numberOr(const YAML::Node &parent, const std::string &key, const std::string &field,
                                double fallback) const
                {
                    return parent[key].IsDefined() ? scalar(parent[key], field + "." + key) : fallback;
                }

                double scalar(const YAML::Node &n, const std::string &field) const
                {
                    if (!n.IsScalar())
                        fail(n, field, "expected a number");
                    try
                    {
                        const double v = n.as<double>();
                        if (!std::isfinite(v))
                            fail(n, field, "must be finite");
                        return v;
                    }
                    catch (const YAML::Exception &)
                    {
                        fail(n, field, "expected a number, got '" + n.Scalar() + "'");
                    }
                }

                int integer(const YAML::Node &parent, const std::string &key, const std::string &field) const
                {
                    const double v = number(parent, key, field);
                    if (v != std::floor(v) || std::abs(v) > 1e9)
                        fail(parent[key], field + "." + key, "expected an integer");
                    return static_cast<int>(v);
                }

                Cell cell(const YAML::Node &parent, const std::string &key, const std::string &field) const
                {
                    const YAML::Node n = parent[key];
                    const std::string f = field + "." + key;
                    if (!n.IsDefined())
                        fail(parent, f, "missing");
                    if (!n.IsSequence() || n.size() != 2)
                        fail(n, f, "expected [x, y]");
                    const double x = scalar(n[0], f), y = scalar(n[1], f);
                    if (x != std::floor(x) || y != std::floor(y))
                        fail(n, f, "expected integer cell coordinates");
                    return {static_cast<int>(x), static_cast<int>(y)};
                }

                std::vector<std::vector<double>> matrix(const YAML::Node &n, const std::string &field, std::size_t rows,
                                                        std::size_t cols) const
                {
                    if (!n.IsSequence() || n.size() != rows)
                        fail(n, field, "expected " + std::to_string(rows) + " rows, got " +
                                           (n.IsSequence() ? std::to_string(n.size()) : std::string("no list")));
                    std::vector<std::vector<double>> out(rows);
                    for (std::size_t r = 0; r < rows; ++r)
                    {
                        const std::string f = field + "[" + std::to_string(r) + "]";
                        if (!n[r].IsSequence() || n[r].size() != cols)
                            fail(n[r], f, "expected " + std::to_string(cols) + " entries, got " +
                                              (n[r].IsSequence() ? std::to_string(n[r].size()) : std::string("no list")));
                        for (std::size_t c = 0; c < cols; ++c)
                        {
                            const double v = scalar(n[r][c], f);
                            if (v < 0.0)
                                fail(n[r][c], f, "travel times must be >= 0");
                            out[r].push_back(v);
                        }
                    }
                    return out;
                }

                const std::string &name() const
                {
                    return name_;
                }

            private:
                std::string name_;
            };

            std::vector<RobotStart> readRobots(const Reader &in, const YAML::Node &root)
            {
                const YAML::Node list = root["robots"];
                if (!list.IsDefined() || !list.IsSequence() || list.size() == 0)
                    in.fail(list.IsDefined() ? list : root, "robots", "expected a non-empty list");
                std::vector<RobotStart> robots;
                std::set<int> ids;
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    const YAML::Node r = list[i];
                    const std::string f = "robots[" + std::to_string(i) + "]";
                    in.onlyKeys(r, f, {"id", "start", "ready"});
                    RobotStart s;
                    s.id = in.integer(r, "id", f);
                    if (!ids.insert(s.id).second)
                        in.fail(r["id"], f + ".id", "duplicate robot id " + std::to_string(s.id));
                    s.cell = in.cell(r, "start", f);
                    s.ready = in.numberOr(r, "ready", f, 0.0);
                    robots.push_back(s);
                }
                return robots;
            }

            std::vector<Task> readTasks(const Reader &in, const YAML::Node &root, bool needLocation,
                                        std::vector<double> &failureDurations)
            {
                const YAML::Node list = root["tasks"];
                if (!list.IsDefined() || !list.IsSequence())
                    in.fail(list.IsDefined() ? list : root, "tasks", "expected a list");
                std::vector<Task> tasks;
                std::set<int> ids;
                for (std::size_t j = 0; j < list.size(); ++j)
                {
                    const YAML::Node n = list[j];
                    const std::string f = "tasks[" + std::to_string(j) + "]";
                    in.onlyKeys(n, f,
                                {"id", "location", "release", "deadline", "duration", "utility", "success",
                                 "failure_duration"});
                    Task t;
                    t.id = in.integer(n, "id", f);
                    if (!ids.insert(t.id).second)
                        in.fail(n["id"], f + ".id", "duplicate task id " + std::to_string(t.id));
                    if (needLocation || n["location"].IsDefined())
                        t.cell = in.cell(n, "location", f);
                    t.release = in.number(n, "release", f);
                    t.deadline = in.number(n, "deadline", f);
                    t.duration = in.number(n, "duration", f);
                    t.utility = in.number(n, "utility", f);
                    t.success = in.numberOr(n, "success", f, 1.0);
                    if (t.duration < 0.0)
                        in.fail(n["duration"], f + ".duration", "must be >= 0");
                    if (t.deadline < t.release)
                        in.fail(n["deadline"], f + ".deadline", "deadline before release");
                    if (t.utility < 0.0)
                        in.fail(n["utility"], f + ".utility", "must be >= 0");
                    if (t.success < 0.0 || t.success > 1.0)
                        in.fail(n["success"], f + ".success", "must be in [0, 1]");
                    const double fd = in.numberOr(n, "failure_duration", f, t.duration);
                    if (fd < 0.0 || fd > t.duration)
                        in.fail(n["failure_duration"], f + ".failure_duration", "must be in [0, duration]");
                    failureDurations.push_back(fd);
                    tasks.push_back(t);
                }
                return tasks;
            }

            TravelModel readModel(const Reader &in, const YAML::Node &u, const std::string &field)
            {
                in.onlyKeys(u, field, {"model", "outcomes"});
                const std::string model = u["model"].IsDefined() && u["model"].IsScalar() ? u["model"].Scalar() : "";
                if (model == "deterministic")
                {
                    if (u["outcomes"].IsDefined())
                        in.fail(u["outcomes"], field + ".outcomes", "not used by the deterministic model");
                    return TravelModel::deterministic();
                }
                if (model != "discrete")
                    in.fail(u, field + ".model", "expected deterministic or discrete");
                const YAML::Node list = u["outcomes"];
                if (!list.IsDefined() || !list.IsSequence() || list.size() == 0)
                    in.fail(list.IsDefined() ? list : u, field + ".outcomes", "expected a non-empty list");
                std::vector<TravelOutcome> outcomes;
                for (std::size_t k = 0; k < list.size(); ++k)
                {
                    const std::string f = field + ".outcomes[" + std::to_string(k) + "]";
                    in.onlyKeys(list[k], f, {"probability", "scale"});
                    outcomes.push_back({in.number(list[k], "probability", f), in.number(list[k], "scale", f)});
                }
                try
                {
                    return TravelModel::discrete(outcomes);
                }
                catch (const InputError &e)
                {
                    in.fail(list, field, e.what());
                }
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
            const Reader in(name);
            YAML::Node root;
            try
            {
                root = YAML::Load(text);
            }
            catch (const YAML::ParserException &e)
            {
                throw InputError(name + ":" + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
            }
            in.onlyKeys(root, "instance", {"now", "robots", "tasks", "travel", "uncertainty", "success_overrides"});
            const double now = in.numberOr(root, "now", "instance", 0.0);
            const YAML::Node travel = root["travel"];
            if (!travel.IsDefined())
                in.fail(root, "travel", "missing (map + speed, or robot_to_task + task_to_task)");
            in.onlyKeys(travel, "travel", {"map", "speed", "robot_to_task", "task_to_task"});
            const bool fromMap = travel["map"].IsDefined();
            const std::vector<RobotStart> robots = readRobots(in, root);
            std::vector<double> failureDurations;
            const std::vector<Task> tasks = readTasks(in, root, fromMap, failureDurations);
            TravelModel model = root["uncertainty"].IsDefined() ? readModel(in, root["uncertainty"], "uncertainty")
                                                                : TravelModel::deterministic();

            auto build = [&]() -> AllocationProblem {
                if (fromMap)
                {
                    if (travel["robot_to_task"].IsDefined() || travel["task_to_task"].IsDefined())
                        in.fail(travel, "travel", "give either map + speed or the two matrices, not both");
                    const double speed = in.number(travel, "speed", "travel");
                    if (!(speed > 0.0))
                        in.fail(travel["speed"], "travel.speed", "must be > 0");
                    const OccupancyGrid grid = readMap(resolve(baseDir, travel["map"].as<std::string>()));
                    for (std::size_t i = 0; i < robots.size(); ++i)
                        if (grid.blocked(robots[i].cell))
                            in.fail(root["robots"][i]["start"], "robots[" + std::to_string(i) + "].start",
                                    "outside the map or on an obstacle");
                    for (std::size_t j = 0; j < tasks.size(); ++j)
                        if (grid.blocked(tasks[j].cell))
                            in.fail(root["tasks"][j]["location"], "tasks[" + std::to_string(j) + "].location",
                                    "outside the map or on an obstacle");
                    const TravelTimes times(grid, speed);
                    return AllocationProblem::fromTravelTimes(robots, tasks, times, model, now);
                }
                if (!travel["robot_to_task"].IsDefined() || !travel["task_to_task"].IsDefined())
                    in.fail(travel, "travel", "needs map + speed, or both robot_to_task and task_to_task");
                auto rt = in.matrix(travel["robot_to_task"], "travel.robot_to_task", robots.size(), tasks.size());
                auto tt = in.matrix(travel["task_to_task"], "travel.task_to_task", tasks.size(), tasks.size());
                return AllocationProblem(robots, tasks, std::move(rt), std::move(tt), model, now);
            };
            AllocationProblem problem = build();
            for (std::size_t j = 0; j < tasks.size(); ++j)
                problem.setFailureDuration(static_cast<std::size_t>(problem.taskIndex(tasks[j].id)),
                                           failureDurations[j]);
            const YAML::Node overrides = root["success_overrides"];
            if (overrides.IsDefined())
            {
                if (!overrides.IsSequence())
                    in.fail(overrides, "success_overrides", "expected a list");
                for (std::size_t k = 0; k < overrides.size(); ++k)
                {
                    const YAML::Node o = overrides[k];
                    const std::string f = "success_overrides[" + std::to_string(k) + "]";
                    in.onlyKeys(o, f, {"robot", "task", "success"});
                    const int ri = problem.robotIndex(in.integer(o, "robot", f));
                    const int ti = problem.taskIndex(in.integer(o, "task", f));
                    if (ri < 0)
                        in.fail(o["robot"], f + ".robot", "unknown robot id");
                    if (ti < 0)
                        in.fail(o["task"], f + ".task", "unknown task id");
                    const double p = in.number(o, "success", f);
                    if (p < 0.0 || p > 1.0)
                        in.fail(o["success"], f + ".success", "must be in [0, 1]");
                    problem.setSuccess(static_cast<std::size_t>(ri), static_cast<std::size_t>(ti), p);
                }
            }
            return problem;
        }

        AllocationProblem readInstance(const std::string &path)
        {
            std::ifstream file(path);
            if (!file)
                throw InputError(path, "cannot open the instance file");
            std::stringstream text;
            text << file.rdbuf();
            const auto slash = path.find_last_of('/');
            return parseInstance(text.str(), path, slash == std::string::npos ? "." : path.substr(0, slash));
        }

        TravelModel readTravelModel(const YAML::Node &node, const std::string &file, const std::string &field)
        {
            return readModel(Reader(file), node, field);
        }
    }  // namespace allocation
}  // namespace fleet
