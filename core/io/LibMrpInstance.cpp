#include "core/io/LibMrpInstance.h"

#include <map>
#include <set>

#include "core/io/MapIO.h"
#include "core/io/YamlFields.h"

namespace fleet
{
    namespace
    {
        Cell readCell(const YamlFields &f, const YAML::Node &node, const std::string &path, const OccupancyGrid &grid)
        {
            const std::vector<int> xy = f.integers(node, path, 2);
            if (!grid.inBounds(xy[0], xy[1]))
                f.fail(node, path,
                       "cell (" + std::to_string(xy[0]) + ", " + std::to_string(xy[1]) + ") is outside the " +
                           std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + " map");
            return {xy[0], xy[1]};
        }
    }  // namespace

    LibMrpInstance readLibMrpInstance(const std::string &path)
    {
        const YAML::Node root = loadYaml(path, path);
        const YamlFields f(path);
        f.onlyKeys(root, "", {"map", "agents"});
        const YAML::Node map = f.child(root, "map", "map", true);
        f.onlyKeys(map, "map", {"dimensions", "obstacles"});
        const std::vector<int> dims =
            f.integers(f.child(map, "dimensions", "map.dimensions", true), "map.dimensions", 2, 1, 100000);
        if (static_cast<long long>(dims[0]) * dims[1] > kMaxMapCells)
            f.fail(map["dimensions"], "map.dimensions", "more than " + std::to_string(kMaxMapCells) + " cells");
        LibMrpInstance instance;
        instance.grid = OccupancyGrid(dims[0], dims[1]);
        const YAML::Node obstacles = f.child(map, "obstacles", "map.obstacles", false);
        if (obstacles)
        {
            const YAML::Node list = f.list(obstacles, "map.obstacles");
            for (std::size_t k = 0; k < list.size(); ++k)
            {
                const Cell c = readCell(f, list[k], YamlFields::index("map.obstacles", k), instance.grid);
                instance.grid.setBlocked(c.x, c.y, true);
            }
        }
        const YAML::Node agents = f.list(f.child(root, "agents", "agents", true), "agents", true);
        std::map<std::pair<int, int>, std::size_t> starts, goals;
        std::set<std::string> names;
        for (std::size_t i = 0; i < agents.size(); ++i)
        {
            const std::string at = YamlFields::index("agents", i);
            f.onlyKeys(agents[i], at, {"name", "start", "goal"});
            const YAML::Node nameNode = f.child(agents[i], "name", YamlFields::join(at, "name"), false);
            const std::string name =
                nameNode ? f.string(nameNode, YamlFields::join(at, "name")) : "agent" + std::to_string(i);
            if (!names.insert(name).second)
                f.fail(nameNode, YamlFields::join(at, "name"), "duplicate agent name '" + name + "'");
            const std::string sp = YamlFields::join(at, "start"), gp = YamlFields::join(at, "goal");
            const YAML::Node sn = f.child(agents[i], "start", sp, true), gn = f.child(agents[i], "goal", gp, true);
            const Cell s = readCell(f, sn, sp, instance.grid), g = readCell(f, gn, gp, instance.grid);
            if (instance.grid.blocked(s))
                f.fail(sn, sp, "the start is on an obstacle");
            if (instance.grid.blocked(g))
                f.fail(gn, gp, "the goal is on an obstacle");
            if (const auto [it, fresh] = starts.emplace(std::make_pair(s.x, s.y), i); !fresh)
                f.fail(sn, sp, "agents " + std::to_string(it->second) + " and " + std::to_string(i) + " share a start");
            if (const auto [it, fresh] = goals.emplace(std::make_pair(g.x, g.y), i); !fresh)
                f.fail(gn, gp, "agents " + std::to_string(it->second) + " and " + std::to_string(i) + " share a goal");
            instance.names.push_back(name);
            instance.starts.push_back(s);
            instance.goals.push_back(g);
        }
        return instance;
    }

    void writeLibMrpInstance(std::ostream &out, const LibMrpInstance &instance)
    {
        const OccupancyGrid &g = instance.grid;
        out << "map:\n  dimensions: [" << g.width() << ", " << g.height()
            << "]\n  obstacles:" << (g.freeCount() == g.cellCount() ? " []\n" : "\n");
        for (int y = 0; y < g.height(); ++y)
            for (int x = 0; x < g.width(); ++x)
                if (g.blocked(x, y))
                    out << "    - [" << x << ", " << y << "]\n";
        out << "agents:\n";
        for (std::size_t i = 0; i < instance.starts.size(); ++i)
        {
            const std::string name = i < instance.names.size() ? instance.names[i] : "agent" + std::to_string(i);
            out << "  - name: " << YAML::Node(name) << "\n    start: [" << instance.starts[i].x << ", "
                << instance.starts[i].y << "]\n    goal: [" << instance.goals[i].x << ", " << instance.goals[i].y
                << "]\n";
        }
    }
}  // namespace fleet
