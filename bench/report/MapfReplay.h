#ifndef FLEET_BENCH_REPORT_MAPFREPLAY_
#define FLEET_BENCH_REPORT_MAPFREPLAY_

#include <string>

#include "planners/mapf/MapfProblem.h"

namespace fleet
{
    /** \brief Writes a replay of a solved MAPF plan: agents move cell to cell one step per time unit, goals are
        marked in each agent's colour. Throws InputError naming \e path when it cannot be written. */
    void writeMapfReplay(const std::string &path, const planners::MapfProblem &problem,
                         const planners::MapfResult &result, const std::string &title);
}  // namespace fleet

#endif
