#include "core/io/MovingAiScenario.h"

#include <map>
#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/TravelTimes.h"

namespace fleet
{
    namespace
    {
        const char *const kFields[9] = {"bucket",  "map",    "map width", "map height",    "start x",
                                        "start y", "goal x", "goal y",    "optimal length"};

        int parseInt(const std::string &text, const std::string &where, int field)
        {
            try
            {
                std::size_t used = 0;
                const long v = std::stol(text, &used);
                if (used != text.size() || v < -1000000000L || v > 1000000000L)
                    throw std::invalid_argument(text);
                return static_cast<int>(v);
            }
            catch (const std::exception &)
            {
                throw InputError(where, std::string("field '") + kFields[field] + "': not an integer: '" + text + "'");
            }
        }

        double parseReal(const std::string &text, const std::string &where, int field)
        {
            try
            {
                std::size_t used = 0;
                const double v = std::stod(text, &used);
                if (used != text.size())
                    throw std::invalid_argument(text);
                return v;
            }
            catch (const std::exception &)
            {
                throw InputError(where, std::string("field '") + kFields[field] + "': not a number: '" + text + "'");
            }
        }

        std::string cellText(const Cell &c)
        {
            return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
        }
    }  // namespace

    std::vector<ScenarioAgent> parseMovingAiScenario(std::istream &in, const std::string &name)
    {
        std::string line;
        if (!std::getline(in, line))
            throw InputError(name + ":1", "empty file, expected 'version 1'");
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        {
            std::istringstream header(line);
            std::string word, version;
            header >> word >> version;
            if (word != "version" || (version != "1" && version != "1.0"))
                throw InputError(name + ":1", "expected 'version 1', got '" + line + "'");
        }
        std::vector<ScenarioAgent> agents;
        int number = 1;
        while (std::getline(in, line))
        {
            ++number;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.find_first_not_of(" \t") == std::string::npos)
                continue;
            const std::string where = name + ":" + std::to_string(number);
            std::vector<std::string> fields;
            std::istringstream ls(line);
            std::string f;
            while (ls >> f)
                fields.push_back(f);
            if (fields.size() != 9)
                throw InputError(where,
                                 "expected 9 fields (bucket, map, width, height, start x, start y, goal x, "
                                 "goal y, optimal length), got " +
                                     std::to_string(fields.size()));
            ScenarioAgent a;
            a.line = number;
            a.bucket = parseInt(fields[0], where, 0);
            a.map = fields[1];
            a.mapWidth = parseInt(fields[2], where, 2);
            a.mapHeight = parseInt(fields[3], where, 3);
            a.start = {parseInt(fields[4], where, 4), parseInt(fields[5], where, 5)};
            a.goal = {parseInt(fields[6], where, 6), parseInt(fields[7], where, 7)};
            a.octileLength = parseReal(fields[8], where, 8);
            agents.push_back(a);
        }
        return agents;
    }

    std::vector<ScenarioAgent> readMovingAiScenario(const std::string &path)
    {
        std::istringstream in(readInputFile(path, "scenario file"));
        return parseMovingAiScenario(in, path);
    }

    std::vector<ScenarioAgent> scenarioInstance(const std::vector<ScenarioAgent> &agents, std::size_t k,
                                                const OccupancyGrid &grid, const std::string &name)
    {
        if (k > agents.size())
            throw InputError("--agents", "asked for " + std::to_string(k) + " agents but " + name + " has only " +
                                             std::to_string(agents.size()));
        std::vector<ScenarioAgent> out(agents.begin(), agents.begin() + static_cast<long>(k));
        std::map<Cell, int> startLine, goalLine;
        for (const ScenarioAgent &a : out)
        {
            const std::string where = name + ":" + std::to_string(a.line);
            if (a.mapWidth != grid.width() || a.mapHeight != grid.height())
                throw InputError(where, "field 'map width'/'map height': " + std::to_string(a.mapWidth) + " x " +
                                            std::to_string(a.mapHeight) + " does not match the map's " +
                                            std::to_string(grid.width()) + " x " + std::to_string(grid.height()));
            if (grid.blocked(a.start))
                throw InputError(where,
                                 "field 'start x'/'start y': " + cellText(a.start) + " is blocked or outside the map");
            if (grid.blocked(a.goal))
                throw InputError(where,
                                 "field 'goal x'/'goal y': " + cellText(a.goal) + " is blocked or outside the map");
            if (!startLine.emplace(a.start, a.line).second)
                throw InputError(where, "field 'start x'/'start y': start " + cellText(a.start) + " repeats line " +
                                            std::to_string(startLine[a.start]));
            if (!goalLine.emplace(a.goal, a.line).second)
                throw InputError(where, "field 'goal x'/'goal y': goal " + cellText(a.goal) + " repeats line " +
                                            std::to_string(goalLine[a.goal]) + " (the instance would be unsolvable)");
        }
        for (const ScenarioAgent &a : out)
            if (!DistanceField(grid, a.start).reachable(a.goal))
                throw InputError(name + ":" + std::to_string(a.line),
                                 "field 'goal x'/'goal y': goal " + cellText(a.goal) +
                                     " cannot be reached from start " + cellText(a.start));
        return out;
    }
}  // namespace fleet
