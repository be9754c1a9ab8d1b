/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/ScheduleYaml.h"

#include <iomanip>

namespace fleet
{
    namespace planners
    {
        void writeScheduleYaml(std::ostream &out, const MapfResult &result)
        {
            out << "statistics:\n"
                << "  cost: " << result.sumOfCosts << '\n'
                << "  makespan: " << result.makespan << '\n'
                << "  runtime: " << std::fixed << std::setprecision(6) << result.runtimeSeconds << '\n'
                << std::defaultfloat << "  highLevelExpanded: " << result.highLevelExpanded << '\n'
                << "  lowLevelExpanded: " << result.lowLevelExpanded << '\n'
                << "schedule:\n";
            for (std::size_t i = 0; i < result.paths.size(); ++i)
            {
                out << "  agent" << i << ":\n";
                for (std::size_t t = 0; t < result.paths[i].size(); ++t)
                    out << "    - x: " << result.paths[i][t].x << '\n'
                        << "      y: " << result.paths[i][t].y << '\n'
                        << "      t: " << t << '\n';
            }
        }
    }  // namespace planners
}  // namespace fleet
