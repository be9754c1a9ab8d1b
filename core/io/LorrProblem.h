#ifndef FLEET_CORE_IO_LORRPROBLEM_
#define FLEET_CORE_IO_LORRPROBLEM_

#include <istream>
#include <string>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    /** \brief A League of Robot Runners (LoRR) problem: a JSON file naming a MovingAI-format map (`mapFile`), an
        agents file (`agentFile`), a tasks file (`taskFile`), the team size (`teamSize`) and the pool multiplier
        `numTasksReveal` (default 1: numTasksReveal x teamSize tasks are revealed at any time, the next one in
        file order whenever one is finished). Locations are row-major cell indices, row * width + column, with
        row 0 the map's first line (fleet's y = row, x = column). Paths in the JSON are relative to its folder. */
    struct LorrProblem
    {
        std::string source;   ///< the problem JSON
        std::string mapFile;  ///< resolved path of the map
        int teamSize{0};      ///< robots of the problem (the first teamSize agents)
        double numTasksReveal{1.0};
        std::vector<int> agents;              ///< start cell index per agent, in file order
        std::vector<std::vector<int>> tasks;  ///< per task its errand cell indices, in the order they are done

        /** \brief The pool of revealed tasks for \e robots robots: floor(numTasksReveal x robots), at least 1. */
        int revealPool(int robots) const;
    };

    /** \brief Reads the problem JSON and the agents and tasks files it names (the map is read by the world).
        Every problem (a missing or mistyped field, an unreadable file, a malformed line, a count that does not
        match the lines, fewer agents than teamSize) is an InputError naming the file (and line) and field. */
    LorrProblem readLorrProblem(const std::string &path);

    /** \brief An agents file: the number of agents n, then n lines of one cell index each. \e name is used in
        messages. */
    std::vector<int> parseLorrAgents(std::istream &in, const std::string &name);

    /** \brief A tasks file: the number of tasks m, then m lines of one or more cell indices (separated by commas or
        blanks; several are errands done in that order). */
    std::vector<std::vector<int>> parseLorrTasks(std::istream &in, const std::string &name);

    /** \brief The cell of row-major index \e index on a map \e width cells wide. */
    inline Cell lorrCell(int index, int width)
    {
        return {index % width, index / width};
    }
}  // namespace fleet

#endif
