#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/io/MapIO.h"

namespace fleet
{
    namespace
    {
        int cellValue(char c)
        {
            switch (c)
            {
                case '.':
                case 'G':
                case 'S':
                    return 0;
                case '@':
                case 'O':
                case 'T':
                case 'W':
                    return 1;
                default:
                    return -1;
            }
        }

        std::string stripCr(std::string line)
        {
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            return line;
        }

        int parseDimension(const std::string &value, const std::string &where, const std::string &key)
        {
            std::size_t used = 0;
            long long n = 0;
            try
            {
                n = std::stoll(value, &used);
            }
            catch (const std::exception &)
            {
                throw InputError(where, "'" + key + "' must be an integer, got '" + value + "'");
            }
            if (used != value.size())
                throw InputError(where, "'" + key + "' must be an integer, got '" + value + "'");
            if (n <= 0 || n > kMaxMapSide)
                throw InputError(where, "'" + key + "' = " + value + " is outside 1.." + std::to_string(kMaxMapSide));
            return static_cast<int>(n);
        }
    }  // namespace

    OccupancyGrid parseMovingAiMap(std::istream &in, const std::string &name)
    {
        std::string line;
        int lineNo = 0;
        auto where = [&](int l) { return name + ":" + std::to_string(l); };
        auto next = [&]() -> bool
        {
            if (!std::getline(in, line))
                return false;
            ++lineNo;
            line = stripCr(line);
            return true;
        };
        if (!next())
            throw InputError(name, "empty file, expected a MovingAI header 'type octile'");
        {
            std::istringstream ss(line);
            std::string key, type;
            ss >> key >> type;
            if (key != "type")
                throw InputError(where(lineNo), "expected 'type octile', got '" + line + "'");
            if (type != "octile")
                throw InputError(where(lineNo), "unsupported map type '" + type + "' (only 'octile')");
        }
        int width = -1, height = -1;
        while (true)
        {
            if (!next())
                throw InputError(where(lineNo), "header ended before the 'map' line");
            std::istringstream ss(line);
            std::string key, value, extra;
            ss >> key >> value >> extra;
            if (key == "map" && value.empty())
                break;
            if (key != "height" && key != "width")
                throw InputError(where(lineNo), "unexpected header line '" + line + "' (expected height, width, map)");
            if (value.empty() || !extra.empty())
                throw InputError(where(lineNo), "expected '" + key + " N', got '" + line + "'");
            int &slot = key == "height" ? height : width;
            if (slot != -1)
                throw InputError(where(lineNo), "'" + key + "' given twice");
            slot = parseDimension(value, where(lineNo), key);
        }
        if (width < 0 || height < 0)
            throw InputError(where(lineNo), std::string("header lacks '") + (width < 0 ? "width" : "height") + "'");
        if (static_cast<long long>(width) * height > kMaxMapCells)
            throw InputError(where(lineNo), "map of " + std::to_string(width) + " x " + std::to_string(height) +
                                                " cells is larger than the limit of " + std::to_string(kMaxMapCells) +
                                                " cells");
        OccupancyGrid grid(width, height);
        for (int y = 0; y < height; ++y)
        {
            if (!next())
                throw InputError(where(lineNo),
                                 "map has " + std::to_string(y) + " rows, header says " + std::to_string(height));
            if (static_cast<int>(line.size()) != width)
                throw InputError(where(lineNo), "row " + std::to_string(y) + " has " + std::to_string(line.size()) +
                                                    " characters, header says width " + std::to_string(width));
            for (int x = 0; x < width; ++x)
            {
                const int v = cellValue(line[static_cast<std::size_t>(x)]);
                if (v < 0)
                    throw InputError(where(lineNo) + ":" + std::to_string(x + 1),
                                     std::string("unknown map character '") + line[static_cast<std::size_t>(x)] + "'");
                if (v)
                    grid.setBlocked(x, y, true);
            }
        }
        while (next())
            if (!line.empty())
                throw InputError(where(lineNo), "more rows than the header's height " + std::to_string(height));
        return grid;
    }

    OccupancyGrid readMovingAiMap(const std::string &path)
    {
        std::istringstream in(readInputFile(path, "map file"));
        return parseMovingAiMap(in, path);
    }
}  // namespace fleet
