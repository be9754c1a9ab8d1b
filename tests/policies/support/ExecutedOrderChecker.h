#ifndef FLEET_TESTS_POLICIES_SUPPORT_EXECUTEDORDERCHECKER_
#define FLEET_TESTS_POLICIES_SUPPORT_EXECUTEDORDERCHECKER_

// An independent check of executed multi-robot plans: it reads the plan (per robot its cells with planned steps)
// and a log of executed move events, and shares no code with the executor it checks.
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/Grid.h"

namespace fleet::testing
{
    /** One executed move: robot \e robot left \e from for \e to; \e begin, \e end: when it started and finished. */
    struct MoveEvent
    {
        double begin{0.0};
        double end{0.0};
        int robot{0};
        Cell from;
        Cell to;
    };

    /** The plan: per robot, its cells (the first one where it starts) and the planned time of reaching each. */
    struct CellPlan
    {
        std::vector<std::vector<Cell>> cells;
        std::vector<std::vector<double>> steps;
    };

    inline std::string cellText(const Cell &c)
    {
        return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    }

    /** Empty when the log is a safe execution of the plan, else the first problem found:
        - every robot's moves follow its planned cells, in order (a prefix of them when \e complete is false);
        - for every cell, the robots entering it (the one starting there first) come in the plan's order, which
          is the order of the planned steps of their visits (only when \e entryOrder);
        - a robot holds the cell it leaves and the cell it enters from the start to the end of a move, and never
          shares a cell with another robot (this excludes robots in one cell and robots swapping along an edge). */
    inline std::string checkExecution(const CellPlan &plan, const std::vector<MoveEvent> &log, bool complete,
                                      bool entryOrder = true)
    {
        const std::size_t n = plan.cells.size();
        // 1. Moves follow the planned cells.
        std::vector<std::vector<MoveEvent>> byRobot(n);
        for (const MoveEvent &e : log)
            byRobot[static_cast<std::size_t>(e.robot)].push_back(e);
        for (std::size_t r = 0; r < n; ++r)
        {
            auto &moves = byRobot[r];
            std::sort(moves.begin(), moves.end(),
                      [](const MoveEvent &a, const MoveEvent &b) { return a.begin < b.begin; });
            if (moves.size() + 1 > plan.cells[r].size() || (complete && moves.size() + 1 != plan.cells[r].size()))
                return "robot " + std::to_string(r) + " made " + std::to_string(moves.size()) + " moves";
            for (std::size_t k = 0; k < moves.size(); ++k)
                if (moves[k].from != plan.cells[r][k] || moves[k].to != plan.cells[r][k + 1] ||
                    moves[k].end < moves[k].begin || (k > 0 && moves[k].begin < moves[k - 1].end))
                    return "robot " + std::to_string(r) + " move " + std::to_string(k) + " is not its planned move";
        }
        // 2. Entry order per cell: planned by step (then robot), executed by the time the move into it began.
        std::map<Cell, std::vector<std::tuple<double, int>>> planned;
        std::map<Cell, std::vector<std::tuple<double, int>>> executed;
        for (std::size_t r = 0; r < n; ++r)
        {
            for (std::size_t k = 0; k < plan.cells[r].size(); ++k)
                planned[plan.cells[r][k]].emplace_back(plan.steps[r][k], static_cast<int>(r));
            executed[plan.cells[r][0]].emplace_back(-1e300, static_cast<int>(r));
        }
        for (const MoveEvent &e : log)
            executed[e.to].emplace_back(e.begin, e.robot);
        for (auto &[cell, visits] : planned)
        {
            if (!entryOrder)
                break;
            std::sort(visits.begin(), visits.end());
            auto &done = executed[cell];
            std::sort(done.begin(), done.end());
            if (done.size() > visits.size() || (complete && done.size() != visits.size()))
                return "cell " + cellText(cell) + ": entered " + std::to_string(done.size()) + " times, planned " +
                       std::to_string(visits.size());
            for (std::size_t v = 0; v < done.size(); ++v)
                if (std::get<1>(done[v]) != std::get<1>(visits[v]))
                    return "cell " + cellText(cell) + ": entry " + std::to_string(v) + " by robot " +
                           std::to_string(std::get<1>(done[v])) + ", planned robot " +
                           std::to_string(std::get<1>(visits[v]));
        }
        // 3. Occupancy: sweep the starts and ends of moves in time order, ends first at equal times.
        std::vector<std::tuple<double, int, std::size_t>> sweep;  // time, 0 end / 1 start, event
        for (std::size_t e = 0; e < log.size(); ++e)
        {
            sweep.emplace_back(log[e].begin, 1, e);
            sweep.emplace_back(log[e].end, 0, e);
        }
        std::sort(sweep.begin(), sweep.end());
        std::map<Cell, std::set<int>> holders;
        for (std::size_t r = 0; r < n; ++r)
            holders[plan.cells[r][0]].insert(static_cast<int>(r));
        for (const auto &[cell, who] : holders)
            if (who.size() > 1)
                return "robots start together in cell " + cellText(cell);
        for (const auto &[time, kind, e] : sweep)
        {
            const MoveEvent &m = log[e];
            if (kind == 0)
            {
                holders[m.from].erase(m.robot);
                continue;
            }
            auto &to = holders[m.to];
            if (!to.empty() && !(to.size() == 1 && *to.begin() == m.robot))
            {
                std::ostringstream text;
                text << "at time " << time << " robot " << m.robot << " entered " << cellText(m.to) << " held by robot "
                     << *to.begin();
                return text.str();
            }
            to.insert(m.robot);
        }
        return "";
    }
}  // namespace fleet::testing

#endif
