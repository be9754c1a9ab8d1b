// fleet_plugin_host PLUGIN PLANNER: loads PLUGIN, solves two agents crossing an empty 8 x 8 grid on rows that
// never meet with PLANNER, and checks the plan itself (moves of one cell or waits, from start to goal, no two
// agents on one cell at one step) and its cost against the analytic optimum, 7 + 7 steps. Exit 0 when all hold.
#include <cstdlib>
#include <iostream>
#include <string>

#include "planners/mapf/SolveMapf.h"
#include "planners/plugin/PluginLoader.h"

namespace
{
    int run(const std::string &plugin, const std::string &planner)
    {
        using namespace fleet;
        const auto names = planners::loadPlannerPlugin(plugin);
        std::cout << "registered:";
        for (const std::string &n : names)
            std::cout << ' ' << n;
        std::cout << '\n';
        planners::MapfProblem problem{OccupancyGrid(8, 8), {{0, 0}, {0, 7}}, {{7, 0}, {7, 7}}};
        const planners::MapfResult result = planners::solveMapf(planner, problem, {}, 10.0);
        if (!result.solved())
        {
            std::cerr << "not solved: " << result.message << '\n';
            return 1;
        }
        long cost = 0;
        for (std::size_t i = 0; i < result.paths.size(); ++i)
        {
            const auto &path = result.paths[i];
            if (path.empty() || path.front() != problem.starts[i] || path.back() != problem.goals[i])
            {
                std::cerr << "agent " << i << ": the path does not join its start and goal\n";
                return 1;
            }
            for (std::size_t t = 1; t < path.size(); ++t)
                if (std::abs(path[t].x - path[t - 1].x) + std::abs(path[t].y - path[t - 1].y) > 1)
                {
                    std::cerr << "agent " << i << ": a jump at step " << t << '\n';
                    return 1;
                }
            cost += static_cast<long>(path.size()) - 1;
        }
        for (std::size_t t = 0; t < result.paths[0].size() && t < result.paths[1].size(); ++t)
            if (result.paths[0][t] == result.paths[1][t])
            {
                std::cerr << "both agents on one cell at step " << t << '\n';
                return 1;
            }
        std::cout << "sum of costs " << cost << '\n';
        return cost == 14 ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::cerr << "usage: fleet_plugin_host PLUGIN PLANNER\n";
        return 2;
    }
    try
    {
        return run(argv[1], argv[2]);
    }
    catch (const std::exception &e)
    {
        std::cerr << "fleet_plugin_host: " << e.what() << '\n';
        return 2;
    }
}
