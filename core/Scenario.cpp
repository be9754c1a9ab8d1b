#include "core/Scenario.h"

#include <limits>
#include <sstream>

#include "core/io/YamlFields.h"

namespace fleet
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        // Ranges of speeds (m/s, rad/s), times (s) and utilities: wide enough for any warehouse, narrow enough that
        // travel times, deadlines and a million tasks' total utility stay finite (docs/scenario.md, "Ranges").
        constexpr double kMinSpeed = 1e-3;
        constexpr double kMaxSpeed = 1e3;
        constexpr double kMaxTime = 1e9;
        constexpr double kMaxUtility = 1e9;

        /** Reads an optional [min, max] range with lo <= min <= max <= hi. */
        void range(const YamlFields &f, const YAML::Node &parent, const std::string &key, const std::string &path,
                   double &min, double &max, double lo, double hi)
        {
            const YAML::Node n = f.child(parent, key, path, false);
            if (!n)
                return;
            const auto v = f.numbers(n, path, 2);
            if (v[0] < lo || v[1] > hi || v[0] > v[1])
            {
                std::ostringstream bounds;
                bounds << lo << " <= min <= max";
                if (hi < kInf)
                    bounds << " <= " << hi;
                f.fail(n, path, "must be [min, max] with " + bounds.str());
            }
            min = v[0];
            max = v[1];
        }

        void readGenerator(const YamlFields &f, const YAML::Node &g, WarehouseParams &p)
        {
            const std::string s = "map.generator.";
            f.onlyKeys(g, "map.generator",
                       {"width", "height", "wall", "aisle_width", "cross_aisle_width", "shelf_depth", "shelf_length",
                        "spawn_depth", "seed"});
            p.width = f.integer(g, "width", s + "width", p.width, 8, 2000);
            p.height = f.integer(g, "height", s + "height", p.height, 8, 2000);
            p.wall = f.integer(g, "wall", s + "wall", p.wall, 0, 100);
            p.aisleWidth = f.integer(g, "aisle_width", s + "aisle_width", p.aisleWidth, 1, 100);
            p.crossAisleWidth = f.integer(g, "cross_aisle_width", s + "cross_aisle_width", p.crossAisleWidth, 1, 100);
            p.shelfDepth = f.integer(g, "shelf_depth", s + "shelf_depth", p.shelfDepth, 1, 100);
            double lo = p.shelfLengthMin, hi = p.shelfLengthMax;
            range(f, g, "shelf_length", s + "shelf_length", lo, hi, 1, 1000);
            p.shelfLengthMin = static_cast<int>(lo);
            p.shelfLengthMax = static_cast<int>(hi);
            p.spawnDepth = f.integer(g, "spawn_depth", s + "spawn_depth", p.spawnDepth, 1, 1000);
            p.seed = static_cast<std::uint64_t>(
                f.integer(g, "seed", s + "seed", static_cast<int>(p.seed), 0, std::numeric_limits<int>::max()));
        }

        void readMap(const YamlFields &f, const YAML::Node &m, const std::string &baseDir, MapSource &out)
        {
            if (!m)
                return;
            f.onlyKeys(m, "map", {"file", "generator"});
            const YAML::Node file = f.child(m, "file", "map.file", false);
            const YAML::Node gen = f.child(m, "generator", "map.generator", false);
            if (file && gen)
                f.fail(m, "map", "give either 'file' or 'generator', not both");
            if (file)
            {
                out.file = f.string(file, "map.file");
                if (!out.file.empty() && out.file[0] != '/' && !baseDir.empty())
                    out.file = baseDir + "/" + out.file;
            }
            else if (gen)
                readGenerator(f, gen, out.generator);
        }

        void readRobots(const YamlFields &f, const YAML::Node &r, Scenario &sc)
        {
            if (!r)
                return;
            f.onlyKeys(r, "robots", {"count", "starts"});
            const YAML::Node starts = f.child(r, "starts", "robots.starts", false);
            if (starts)
            {
                f.list(starts, "robots.starts", true);
                for (std::size_t i = 0; i < starts.size(); ++i)
                {
                    const std::string path = "robots.starts[" + std::to_string(i) + "]";
                    const auto v = f.numbers(starts[i], path, 3);
                    sc.robotStarts.push_back({v[0], v[1], v[2]});
                }
                sc.robotCount = static_cast<int>(sc.robotStarts.size());
                if (const YAML::Node count = f.child(r, "count", "robots.count", false);
                    count.IsDefined() && f.integer(count, "robots.count", 1, 100000) != sc.robotCount)
                    f.fail(count, "robots.count", "does not match the number of starts");
            }
            else
                sc.robotCount = f.integer(r, "count", "robots.count", sc.robotCount, 1, 100000);
        }

        void readLimits(const YamlFields &f, const YAML::Node &l, RobotLimits &lim)
        {
            if (!l)
                return;
            f.onlyKeys(l, "limits", {"v_max", "omega_max", "radius", "footprint", "box", "delta_min", "nominal_speed"});
            lim.vMax = f.number(l, "v_max", "limits.v_max", lim.vMax, kMinSpeed, kMaxSpeed);
            lim.omegaMax = f.number(l, "omega_max", "limits.omega_max", lim.omegaMax, kMinSpeed, kMaxSpeed);
            lim.radius = f.number(l, "radius", "limits.radius", lim.radius, 1e-3, 100.0);
            lim.deltaMin = f.number(l, "delta_min", "limits.delta_min", lim.deltaMin, 0.0, 100.0);
            lim.nominalSpeed =
                f.number(l, "nominal_speed", "limits.nominal_speed", lim.nominalSpeed, kMinSpeed, kMaxSpeed);
            if (const YAML::Node fp = f.child(l, "footprint", "limits.footprint", false); fp.IsDefined())
                lim.footprint = f.choice<FootprintShape>(
                    fp, "limits.footprint", {{"disc", FootprintShape::Disc}, {"box", FootprintShape::Box}});
            if (const YAML::Node box = f.child(l, "box", "limits.box", false); box.IsDefined())
            {
                const auto v = f.numbers(box, "limits.box", 2, 1e-3, 100.0);  // [length, width], both > 0
                lim.boxLength = v[0];
                lim.boxWidth = v[1];
            }
            if (lim.nominalSpeed > lim.vMax)
                f.fail(l["nominal_speed"].IsDefined() ? l["nominal_speed"] : l, "limits.nominal_speed",
                       "must not exceed limits.v_max");
        }

        void readController(const YamlFields &f, const YAML::Node &c, ControllerGains &g)
        {
            if (!c)
                return;
            f.onlyKeys(c, "controller",
                       {"k_v", "k_omega", "waypoint_tolerance", "arrival_tolerance", "heading_scaling", "heading_gate",
                        "straight_run_speed"});
            g.kV = f.number(c, "k_v", "controller.k_v", g.kV, 0.0, 1e3, true);
            g.kOmega = f.number(c, "k_omega", "controller.k_omega", g.kOmega, 0.0, 1e3, true);
            g.waypointTolerance = f.number(c, "waypoint_tolerance", "controller.waypoint_tolerance",
                                           g.waypointTolerance, 0.0, 10.0, true);
            g.arrivalTolerance =
                f.number(c, "arrival_tolerance", "controller.arrival_tolerance", g.arrivalTolerance, 0.0, 10.0, true);
            g.headingScaling = f.boolean(c, "heading_scaling", "controller.heading_scaling", g.headingScaling);
            g.headingGate = f.number(c, "heading_gate", "controller.heading_gate", g.headingGate, 0.0, M_PI, true);
            g.straightRunSpeed =
                f.boolean(c, "straight_run_speed", "controller.straight_run_speed", g.straightRunSpeed);
        }

        void readNoise(const YamlFields &f, const YAML::Node &n, ActuationNoise &a)
        {
            if (!n)
                return;
            f.onlyKeys(n, "noise", {"sigma_v", "sigma_omega"});
            a.sigmaV = f.number(n, "sigma_v", "noise.sigma_v", a.sigmaV, 0.0, 100.0);
            a.sigmaOmega = f.number(n, "sigma_omega", "noise.sigma_omega", a.sigmaOmega, 0.0, 100.0);
        }

        Task readTask(const YamlFields &f, const YAML::Node &t, const std::string &path)
        {
            f.onlyKeys(t, path, {"id", "location", "release", "deadline", "duration", "utility", "success"});
            Task task;
            task.id = f.integer(f.child(t, "id", path + ".id", true), path + ".id", 0, std::numeric_limits<int>::max());
            const auto loc = f.integers(f.child(t, "location", path + ".location", true), path + ".location", 2);
            task.cell = {loc[0], loc[1]};
            task.release = f.number(f.child(t, "release", path + ".release", true), path + ".release", 0.0, kMaxTime);
            task.deadline =
                f.number(f.child(t, "deadline", path + ".deadline", true), path + ".deadline", 0.0, kMaxTime);
            task.duration =
                f.number(f.child(t, "duration", path + ".duration", true), path + ".duration", 0.0, kMaxTime, true);
            task.utility =
                f.number(f.child(t, "utility", path + ".utility", true), path + ".utility", 0.0, kMaxUtility, true);
            task.success = f.number(t, "success", path + ".success", 1.0, 0.0, 1.0);
            if (task.deadline < task.release)
                f.fail(t["deadline"], path + ".deadline", "deadline is before the release time");
            if (task.release + task.duration > task.deadline)
                f.fail(t["deadline"], path + ".deadline", "window [release, deadline] is shorter than the duration");
            return task;
        }

        void readTasks(const YamlFields &f, const YAML::Node &t, Scenario &sc)
        {
            if (!t)
                return;
            f.onlyKeys(
                t, "tasks",
                {"count", "release", "duration", "utility", "success", "slack", "avoid_spawn_zone", "list", "reveal"});
            TaskGeneratorParams &g = sc.taskGenerator;
            if (const YAML::Node list = f.child(t, "list", "tasks.list", false); list.IsDefined())
            {
                f.list(list, "tasks.list");
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    sc.tasks.push_back(readTask(f, list[i], "tasks.list[" + std::to_string(i) + "]"));
                    for (std::size_t k = 0; k + 1 < sc.tasks.size(); ++k)
                        if (sc.tasks[k].id == sc.tasks.back().id)
                            f.fail(list[i]["id"], "tasks.list[" + std::to_string(i) + "].id",
                                   "duplicate task id " + std::to_string(sc.tasks.back().id));
                }
                g.count = static_cast<int>(sc.tasks.size());
            }
            else
                g.count = f.integer(t, "count", "tasks.count", g.count, 0, 1000000);
            range(f, t, "release", "tasks.release", g.releaseMin, g.releaseMax, 0.0, kMaxTime);
            range(f, t, "duration", "tasks.duration", g.durationMin, g.durationMax, 1e-9, kMaxTime);
            range(f, t, "utility", "tasks.utility", g.utilityMin, g.utilityMax, 1e-9, kMaxUtility);
            range(f, t, "success", "tasks.success", g.successMin, g.successMax, 0.0, 1.0);
            range(f, t, "slack", "tasks.slack", g.slackMin, g.slackMax, 0.0, kMaxTime);
            g.avoidSpawnZone = f.boolean(t, "avoid_spawn_zone", "tasks.avoid_spawn_zone", g.avoidSpawnZone);
            if (const YAML::Node rv = f.child(t, "reveal", "tasks.reveal", false); rv.IsDefined())
                sc.revealAtRelease = f.choice(rv, "tasks.reveal", {"at_start", "at_release"}) == 1;
        }

        Scenario fromNode(const YAML::Node &root, const std::string &name, const std::string &baseDir)
        {
            const YamlFields f(name);
            f.onlyKeys(root, "",
                       {"name", "seed", "dt", "max_steps", "map", "robots", "limits", "controller", "noise", "tasks",
                        "estimation", "policy"});
            Scenario sc;
            sc.source = name;
            if (const YAML::Node n = f.child(root, "name", "name", false); n.IsDefined())
                sc.name = f.string(n, "name");
            sc.seed =
                static_cast<std::uint64_t>(f.integer(root, "seed", "seed", 1, 0, std::numeric_limits<int>::max()));
            sc.dt = f.number(root, "dt", "dt", sc.dt, 0.0, 10.0, true);
            sc.maxSteps = f.integer(root, "max_steps", "max_steps", sc.maxSteps, 1, 100000000);
            auto section = [&](const char *key) { return f.child(root, key, key, false); };
            readMap(f, section("map"), baseDir, sc.map);
            readRobots(f, section("robots"), sc);
            readLimits(f, section("limits"), sc.limits);
            readController(f, section("controller"), sc.controller);
            readNoise(f, section("noise"), sc.noise);
            readTasks(f, section("tasks"), sc);
            // Raw sections for the libraries that read them (assigning a missing node would throw).
            if (root["estimation"])
                sc.estimation = root["estimation"];
            if (root["policy"])
                sc.policy = root["policy"];
            return sc;
        }

        std::string folderOf(const std::string &path)
        {
            const auto slash = path.find_last_of('/');
            return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
        }
    }  // namespace

    Scenario loadScenario(const std::string &path)
    {
        return fromNode(loadYaml(path, path), path, folderOf(path));
    }

    Scenario parseScenario(const std::string &yamlText, const std::string &name, const std::string &baseDir)
    {
        return fromNode(loadYaml(yamlText, name, true), name, baseDir);
    }

    Scenario defaultScenario()
    {
        return parseScenario(defaultScenarioText(), "<embedded default>", ".");
    }
}  // namespace fleet
