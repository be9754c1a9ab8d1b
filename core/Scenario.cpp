#include "core/Scenario.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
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

        std::string num(double v)
        {
            std::ostringstream out;
            out << std::setprecision(4) << v;
            return out.str();
        }

        /** The metric frame of a scenario: the `units` field and, for a ROS map, its metadata (the resolution that of
            the cells the episode uses) and height in those cells, read once with the map section. */
        struct MetricFrame
        {
            YAML::Node node;
            MapInfo info;
            int height{0};
        };

        /** A length (a speed when \e speed) of the scenario, in [lo, hi] cells (cells/s): in cells, or with
            units: metres in metres (m/s), converted to cells and noted. With metres a \e required field must be
            given: its default is in cells. */
        double length(const YamlFields &f, const YAML::Node &parent, const std::string &key, const std::string &path,
                      double fallback, double lo, double hi, ScenarioUnits &u, bool speed, bool required,
                      bool loOpen = false)
        {
            if (!u.metres)
                return f.number(parent, key, path, fallback, lo, hi, loOpen);
            const YAML::Node n = f.child(parent, key, path, false);
            if (!n)
            {
                if (required)
                    f.fail(parent, path,
                           std::string("required with units: metres (its default, ") + num(fallback) +
                               (speed ? " cells/s" : " cells") + ", is in cells)");
                return fallback;
            }
            const double r = u.metresPerCell;
            const double metres = f.number(n, path, lo * r, hi * r, loOpen);
            const double cells = metres / r;
            u.conversions.push_back(key + " " + num(metres) + (speed ? " m/s = " : " m = ") + num(cells) +
                                    (speed ? " cells/s" : " cells"));
            return cells;
        }

        /** A position field: with units: metres a metric point [x, y] of the map frame, the cell holding it;
            else a cell index [x, y]. */
        Cell position(const YamlFields &f, const YAML::Node &n, const std::string &path, const ScenarioUnits &u,
                      const MetricFrame &frame)
        {
            if (u.metres)
            {
                const auto v = f.numbers(n, path, 2, -1e9, 1e9);
                return metricCell(frame.info, frame.height, v[0], v[1]);
            }
            const auto v = f.integers(n, path, 2, -1000000, 1000000);
            return {v[0], v[1]};
        }

        /** `units: cells|metres`; metres need a metric map, read here for its resolution, origin and height. */
        void readUnits(const YamlFields &f, const YAML::Node &root, Scenario &sc, MetricFrame &frame)
        {
            frame.node = f.child(root, "units", "units", false);
            if (!frame.node || f.choice(frame.node, "units", {"cells", "metres"}) == 0)
                return;
            const std::string what = sc.map.lorr           ? "the League of Robot Runners problem's map"
                                     : sc.map.file.empty() ? std::string("the generated warehouse")
                                                           : "map " + sc.map.file;
            if (sc.map.lorr || !isRosMapPath(sc.map.file))
                f.fail(frame.node, "units",
                       "metres need a metric map (map.file naming a ROS map_server .yaml); " + what +
                           " has no resolution");
            if (frame.info.originYaw != 0.0)
                f.fail(frame.node, "units",
                       "map " + sc.map.file + " has origin yaw " + num(frame.info.originYaw) +
                           " rad; metres need an unrotated map frame (yaw 0)");
            sc.units.metres = true;
            sc.units.metresPerCell = frame.info.resolution;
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

        std::string relativeTo(const std::string &baseDir, const std::string &file)
        {
            return !file.empty() && file[0] != '/' && !baseDir.empty() ? baseDir + "/" + file : file;
        }

        void readMap(const YamlFields &f, const YAML::Node &m, const std::string &baseDir, Scenario &sc,
                     MetricFrame &frame)
        {
            if (!m)
                return;
            MapSource &out = sc.map;
            f.onlyKeys(m, "map", {"file", "generator", "lorr", "unknown", "cell_size"});
            const YAML::Node file = f.child(m, "file", "map.file", false);
            const YAML::Node gen = f.child(m, "generator", "map.generator", false);
            const YAML::Node lorr = f.child(m, "lorr", "map.lorr", false);
            if ((file ? 1 : 0) + (gen ? 1 : 0) + (lorr ? 1 : 0) > 1)
                f.fail(m, "map", "give one of 'file', 'generator' and 'lorr'");
            if (file)
                out.file = relativeTo(baseDir, f.string(file, "map.file"));
            else if (gen)
                readGenerator(f, gen, out.generator);
            else if (lorr)
            {
                // A problem (or a file it names) that cannot be read is reported at the scenario's field too.
                try
                {
                    out.lorr = std::make_shared<const LorrProblem>(
                        readLorrProblem(relativeTo(baseDir, f.string(lorr, "map.lorr"))));
                }
                catch (const InputError &e)
                {
                    f.fail(lorr, "map.lorr", e.what());
                }
                out.file = out.lorr->mapFile;
                sc.robotCount = out.lorr->teamSize;
            }
            if (const YAML::Node unknown = f.child(m, "unknown", "map.unknown", false); unknown)
            {
                if (!file || !isRosMapPath(out.file))
                    f.fail(unknown, "map.unknown", "applies to a ROS map_server map (map.file naming a .yaml)");
                out.unknown = f.choice<UnknownSpace>(
                    unknown, "map.unknown", {{"occupied", UnknownSpace::Occupied}, {"free", UnknownSpace::Free}});
            }
            // A ROS map is read here (its resolution converts metres and cell sizes), so one that cannot be read is
            // reported at the scenario's field.
            MapInfo &info = frame.info;
            OccupancyGrid grid;
            if (file && isRosMapPath(out.file))
            {
                try
                {
                    grid = readRosMap(out.file, &info, out.unknown);
                }
                catch (const InputError &e)
                {
                    f.fail(file, "map.file", e.what());
                }
            }
            if (const YAML::Node cell = f.child(m, "cell_size", "map.cell_size", false); cell)
            {
                if (!file || !isRosMapPath(out.file))
                    f.fail(cell, "map.cell_size", "applies to a ROS map_server map (map.file naming a .yaml)");
                out.cellSize = f.number(cell, "map.cell_size", kMinMapResolution, kMaxMapResolution);
                out.cellFactor = cellSizeFactor(out.cellSize, info.resolution);
                if (out.cellFactor == 0)
                    f.fail(cell, "map.cell_size",
                           "planning cells of " + num(out.cellSize) +
                               " m must be a whole number (at least 1) of the map's " + num(info.resolution) +
                               " m cells");
                info.resolution = out.cellSize;
            }
            frame.height = out.cellFactor > 1 ? coarsenGrid(grid, out.cellFactor).height() : grid.height();
        }

        void readRobots(const YamlFields &f, const YAML::Node &r, Scenario &sc, const MetricFrame &frame)
        {
            if (!r)
                return;
            f.onlyKeys(r, "robots", {"count", "starts"});
            const YAML::Node starts = f.child(r, "starts", "robots.starts", false);
            if (starts && sc.map.lorr)
                f.fail(starts, "robots.starts", "the League of Robot Runners problem (map.lorr) gives the starts");
            if (starts)
            {
                f.list(starts, "robots.starts", true);
                for (std::size_t i = 0; i < starts.size(); ++i)
                {
                    const std::string path = "robots.starts[" + std::to_string(i) + "]";
                    const auto v = f.numbers(starts[i], path, 3);
                    if (sc.units.metres)
                    {
                        // The map frame's y axis points up the image, the grid's down: headings change sign.
                        const Vec2 c = cellCentre(metricCell(frame.info, frame.height, v[0], v[1]));
                        sc.robotStarts.push_back({c.x, c.y, -v[2]});
                    }
                    else
                    {
                        const int x = f.integer(starts[i][0], YamlFields::index(path, 0), -1000000, 1000000);
                        const int y = f.integer(starts[i][1], YamlFields::index(path, 1), -1000000, 1000000);
                        const Vec2 c = cellCentre({x, y});
                        sc.robotStarts.push_back({c.x, c.y, v[2]});
                    }
                    sc.startFields.push_back(f.where(starts[i], path));
                }
                sc.robotCount = static_cast<int>(sc.robotStarts.size());
                if (const YAML::Node count = f.child(r, "count", "robots.count", false);
                    count.IsDefined() && f.integer(count, "robots.count", 1, 100000) != sc.robotCount)
                    f.fail(count, "robots.count", "does not match the number of starts");
            }
            else
                sc.robotCount = f.integer(r, "count", "robots.count", sc.robotCount, 1, 100000);
            if (sc.map.lorr && static_cast<std::size_t>(sc.robotCount) > sc.map.lorr->agents.size())
                f.fail(r["count"], "robots.count",
                       "the League of Robot Runners problem lists " + std::to_string(sc.map.lorr->agents.size()) +
                           " agents");
        }

        void readLimits(const YamlFields &f, const YAML::Node &l, RobotLimits &lim, ScenarioUnits &u,
                        const MetricFrame &frame)
        {
            if (!l)
            {
                if (u.metres)
                    f.fail(frame.node, "units",
                           "metres need the robot's limits.radius, limits.v_max, limits.nominal_speed and "
                           "limits.delta_min in metres");
                return;
            }
            f.onlyKeys(l, "limits", {"v_max", "omega_max", "radius", "footprint", "box", "delta_min", "nominal_speed"});
            lim.vMax = length(f, l, "v_max", "limits.v_max", lim.vMax, kMinSpeed, kMaxSpeed, u, true, true);
            lim.omegaMax = f.number(l, "omega_max", "limits.omega_max", lim.omegaMax, kMinSpeed, kMaxSpeed);
            lim.radius = length(f, l, "radius", "limits.radius", lim.radius, 1e-3, 100.0, u, false, true);
            lim.deltaMin = length(f, l, "delta_min", "limits.delta_min", lim.deltaMin, 0.0, 100.0, u, false, true);
            lim.nominalSpeed = length(f, l, "nominal_speed", "limits.nominal_speed", lim.nominalSpeed, kMinSpeed,
                                      kMaxSpeed, u, true, true);
            if (const YAML::Node fp = f.child(l, "footprint", "limits.footprint", false); fp.IsDefined())
                lim.footprint = f.choice<FootprintShape>(
                    fp, "limits.footprint", {{"disc", FootprintShape::Disc}, {"box", FootprintShape::Box}});
            if (const YAML::Node box = f.child(l, "box", "limits.box", false); box.IsDefined())
            {
                const double r = u.metresPerCell;  // [length, width], both > 0
                const auto v = f.numbers(box, "limits.box", 2, 1e-3 * r, 100.0 * r);
                lim.boxLength = v[0] / r;
                lim.boxWidth = v[1] / r;
                if (u.metres)
                    u.conversions.push_back("box " + num(v[0]) + " x " + num(v[1]) + " m = " + num(lim.boxLength) +
                                            " x " + num(lim.boxWidth) + " cells");
            }
            if (lim.nominalSpeed > lim.vMax)
                f.fail(l["nominal_speed"].IsDefined() ? l["nominal_speed"] : l, "limits.nominal_speed",
                       "must not exceed limits.v_max");
        }

        void readController(const YamlFields &f, const YAML::Node &c, ControllerGains &g, ScenarioUnits &u)
        {
            if (!c)
                return;
            f.onlyKeys(c, "controller",
                       {"k_v", "k_omega", "waypoint_tolerance", "arrival_tolerance", "heading_scaling", "heading_gate",
                        "straight_run_speed", "line_lookahead"});
            g.kV = f.number(c, "k_v", "controller.k_v", g.kV, 0.0, 1e3, true);
            g.kOmega = f.number(c, "k_omega", "controller.k_omega", g.kOmega, 0.0, 1e3, true);
            g.waypointTolerance = length(f, c, "waypoint_tolerance", "controller.waypoint_tolerance",
                                         g.waypointTolerance, 0.0, 10.0, u, false, false, true);
            g.arrivalTolerance = length(f, c, "arrival_tolerance", "controller.arrival_tolerance", g.arrivalTolerance,
                                        0.0, 10.0, u, false, false, true);
            g.headingScaling = f.boolean(c, "heading_scaling", "controller.heading_scaling", g.headingScaling);
            g.headingGate = f.number(c, "heading_gate", "controller.heading_gate", g.headingGate, 0.0, M_PI, true);
            g.straightRunSpeed =
                f.boolean(c, "straight_run_speed", "controller.straight_run_speed", g.straightRunSpeed);
            g.lineLookahead = length(f, c, "line_lookahead", "controller.line_lookahead", g.lineLookahead, 0.0, 10.0, u,
                                     false, false);
        }

        void readNoise(const YamlFields &f, const YAML::Node &n, ActuationNoise &a, ScenarioUnits &u)
        {
            if (!n)
                return;
            f.onlyKeys(n, "noise", {"sigma_v", "sigma_omega"});
            a.sigmaV = length(f, n, "sigma_v", "noise.sigma_v", a.sigmaV, 0.0, 100.0, u, true, false);
            a.sigmaOmega = f.number(n, "sigma_omega", "noise.sigma_omega", a.sigmaOmega, 0.0, 100.0);
        }

        Task readTask(const YamlFields &f, const YAML::Node &t, const std::string &path, const ScenarioUnits &u,
                      const MetricFrame &frame)
        {
            f.onlyKeys(t, path, {"id", "location", "release", "deadline", "duration", "utility", "success"});
            Task task;
            task.id = f.integer(f.child(t, "id", path + ".id", true), path + ".id", 0, std::numeric_limits<int>::max());
            task.cell = position(f, f.child(t, "location", path + ".location", true), path + ".location", u, frame);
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

        /** `tasks.zones`: name -> [[x, y, width, height], ...]. */
        std::vector<TaskZone> readZones(const YamlFields &f, const YAML::Node &z)
        {
            std::vector<TaskZone> zones;
            if (!z)
                return zones;
            if (!z.IsMap())
                f.fail(z, "tasks.zones", "expected a mapping of zone names to lists of [x, y, width, height]");
            for (const auto &kv : z)
            {
                TaskZone zone;
                zone.name = kv.first.as<std::string>();
                const std::string path = "tasks.zones." + zone.name;
                f.list(kv.second, path, true);
                for (std::size_t i = 0; i < kv.second.size(); ++i)
                {
                    const auto v = f.integers(kv.second[i], YamlFields::index(path, i), 4, 0, 1000000);
                    if (v[2] < 1 || v[3] < 1)
                        f.fail(kv.second[i], YamlFields::index(path, i), "width and height must be at least 1");
                    zone.rects.push_back({v[0], v[1], v[2], v[3]});
                }
                zones.push_back(zone);
            }
            return zones;
        }

        /** `tasks.stream`: lifelong arrivals (docs/scenario.md, "Lifelong tasks"). */
        void readStream(const YamlFields &f, const YAML::Node &t, Scenario &sc)
        {
            const YAML::Node s = f.child(t, "stream", "tasks.stream", false);
            const YAML::Node zonesNode = f.child(t, "zones", "tasks.zones", false);
            const std::vector<TaskZone> zones = readZones(f, zonesNode);
            if (!s)
            {
                if (zonesNode)
                    f.fail(zonesNode, "tasks.zones", "zones are used by tasks.stream.zones; there is no stream");
                return;
            }
            f.onlyKeys(s, "tasks.stream", {"horizon", "arrivals", "zones"});
            for (const char *key : {"count", "list", "release"})
                if (t[key])
                    f.fail(t[key], std::string("tasks.") + key,
                           "a stream draws its tasks over time (tasks.stream): remove this key");
            if (t["reveal"] && !sc.revealAtRelease)
                f.fail(t["reveal"], "tasks.reveal", "stream tasks are revealed at their release: remove this key");
            TaskStream &st = sc.stream;
            st.enabled = true;
            sc.revealAtRelease = true;
            st.horizon =
                f.number(f.child(s, "horizon", "tasks.stream.horizon", true), "tasks.stream.horizon", 0.0, 1e7, true);
            sc.maxSteps = static_cast<int>(std::ceil(st.horizon / sc.dt - 1e-9));
            const YAML::Node arrivals = f.child(s, "arrivals", "tasks.stream.arrivals", !sc.map.lorr);
            if (arrivals && sc.map.lorr)
                f.fail(arrivals, "tasks.stream.arrivals",
                       "the League of Robot Runners problem (map.lorr) gives the tasks and their order");
            if (arrivals)
            {
                f.onlyKeys(arrivals, "tasks.stream.arrivals", {"poisson", "times"});
                const YAML::Node rate = f.child(arrivals, "poisson", "tasks.stream.arrivals.poisson", false);
                const YAML::Node times = f.child(arrivals, "times", "tasks.stream.arrivals.times", false);
                if ((rate ? 1 : 0) + (times ? 1 : 0) != 1)
                    f.fail(arrivals, "tasks.stream.arrivals", "give one of 'poisson' (tasks per second) and 'times'");
                if (rate)
                    st.rate = f.number(rate, "tasks.stream.arrivals.poisson", 0.0, 1e4, true);
                else
                {
                    st.releaseTimes = f.numbers(times, "tasks.stream.arrivals.times", 0, 0.0, st.horizon);
                    if (!std::is_sorted(st.releaseTimes.begin(), st.releaseTimes.end()))
                        f.fail(times, "tasks.stream.arrivals.times", "release times must be in increasing order");
                }
            }
            if (const YAML::Node names = f.child(s, "zones", "tasks.stream.zones", false); names)
            {
                if (sc.map.lorr)
                    f.fail(names, "tasks.stream.zones", "the League of Robot Runners problem gives the task cells");
                f.list(names, "tasks.stream.zones", true);
                for (std::size_t i = 0; i < names.size(); ++i)
                {
                    const std::string name = f.string(names[i], YamlFields::index("tasks.stream.zones", i));
                    const auto z = std::find_if(zones.begin(), zones.end(),
                                                [&](const TaskZone &zone) { return zone.name == name; });
                    if (z == zones.end())
                        f.fail(names[i], YamlFields::index("tasks.stream.zones", i),
                               "no zone '" + name + "' in tasks.zones");
                    st.zones.push_back(*z);
                }
            }
            else if (zonesNode)
                f.fail(zonesNode, "tasks.zones", "no zone is named in tasks.stream.zones");
        }

        void readTasks(const YamlFields &f, const YAML::Node &t, Scenario &sc, const MetricFrame &frame)
        {
            if (!t)
                return;
            f.onlyKeys(t, "tasks",
                       {"count", "release", "duration", "utility", "success", "slack", "avoid_spawn_zone", "list",
                        "reveal", "stream", "zones"});
            TaskGeneratorParams &g = sc.taskGenerator;
            if (const YAML::Node list = f.child(t, "list", "tasks.list", false); list.IsDefined())
            {
                f.list(list, "tasks.list");
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    const std::string path = "tasks.list[" + std::to_string(i) + "]";
                    sc.tasks.push_back(readTask(f, list[i], path, sc.units, frame));
                    sc.taskFields.push_back(f.where(list[i]["location"], path + ".location"));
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
            readStream(f, t, sc);
        }

        Scenario fromNode(const YAML::Node &root, const std::string &name, const std::string &baseDir)
        {
            const YamlFields f(name);
            f.onlyKeys(root, "",
                       {"name", "seed", "dt", "max_steps", "units", "map", "robots", "limits", "controller", "noise",
                        "tasks", "estimation", "policy"});
            Scenario sc;
            sc.source = name;
            if (const YAML::Node n = f.child(root, "name", "name", false); n.IsDefined())
                sc.name = f.string(n, "name");
            sc.seed =
                static_cast<std::uint64_t>(f.integer(root, "seed", "seed", 1, 0, std::numeric_limits<int>::max()));
            sc.dt = f.number(root, "dt", "dt", sc.dt, 0.0, 10.0, true);
            sc.maxSteps = f.integer(root, "max_steps", "max_steps", sc.maxSteps, 1, 100000000);
            const YAML::Node maxSteps = root["max_steps"];
            auto section = [&](const char *key) { return f.child(root, key, key, false); };
            MetricFrame frame;
            readMap(f, section("map"), baseDir, sc, frame);
            readUnits(f, root, sc, frame);
            readRobots(f, section("robots"), sc, frame);
            readLimits(f, section("limits"), sc.limits, sc.units, frame);
            readController(f, section("controller"), sc.controller, sc.units);
            readNoise(f, section("noise"), sc.noise, sc.units);
            readTasks(f, section("tasks"), sc, frame);
            if (sc.map.lorr && !sc.stream.enabled)
                f.fail(root["tasks"], "tasks.stream",
                       "a League of Robot Runners problem (map.lorr) needs tasks.stream");
            if (sc.stream.enabled && maxSteps)
                f.fail(maxSteps, "max_steps", "a task stream's episode lasts tasks.stream.horizon: remove this key");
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

    std::string describeMap(const Scenario &scenario)
    {
        const MapSource &m = scenario.map;
        if (m.lorr || !isRosMapPath(m.file))
            return {};
        MapInfo info;
        const OccupancyGrid grid = readScenarioMap(m, &info);
        std::ostringstream out;
        out << "map " << m.file << ": " << num(info.resolution) << " m/cell";
        if (m.cellFactor > 1)
            out << " (map.cell_size: " << m.cellFactor << " x " << m.cellFactor << " pixels of "
                << num(info.resolution / m.cellFactor) << " m)";
        out << ", origin (" << num(info.originX) << ", " << num(info.originY) << ") m, " << grid.width() << " x "
            << grid.height() << " cells; " << info.unknownCells << " unknown cells made "
            << (m.unknown == UnknownSpace::Free ? "free" : "occupied");
        if (scenario.units.metres)
            for (const std::string &c : scenario.units.conversions)
                out << "; " << c;
        else
            out << "; lengths in cells: radius " << num(scenario.limits.radius)
                << " cells = " << num(scenario.limits.radius * info.resolution) << " m";
        return out.str();
    }

    OccupancyGrid readScenarioMap(const MapSource &map, MapInfo *info)
    {
        MapInfo meta;
        OccupancyGrid grid = readMap(map.file, &meta, map.unknown);
        if (map.cellFactor > 1)
        {
            grid = coarsenGrid(grid, map.cellFactor);
            meta.resolution = map.cellSize;
        }
        if (info)
            *info = meta;
        return grid;
    }

    Scenario defaultScenario()
    {
        return parseScenario(defaultScenarioText(), "<embedded default>", ".");
    }
}  // namespace fleet
