#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/io/MapIO.h"

namespace fleet
{
    OccupancyGrid parseAsciiMap(std::istream &in, const std::string &name)
    {
        std::string line;
        int lineNo = 0;
        auto where = [&] { return name + ":" + std::to_string(lineNo); };
        int width = 0, height = 0;
        bool header = false;
        while (!header && std::getline(in, line))
        {
            ++lineNo;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.empty() || line[0] == '#')
                continue;
            std::istringstream ss(line);
            std::string magic, extra;
            long long w = 0, h = 0;
            if (!(ss >> magic >> w >> h) || magic != "fleet-grid" || (ss >> extra))
                throw InputError(where(), "expected 'fleet-grid WIDTH HEIGHT', got '" + line + "'");
            if (w <= 0 || h <= 0 || w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells)
                throw InputError(where(), "absurd dimensions " + std::to_string(w) + " x " + std::to_string(h));
            width = static_cast<int>(w);
            height = static_cast<int>(h);
            header = true;
        }
        if (!header)
            throw InputError(name, "no 'fleet-grid WIDTH HEIGHT' header");
        OccupancyGrid grid(width, height);
        for (int y = 0; y < height; ++y)
        {
            if (!std::getline(in, line))
                throw InputError(where(),
                                 "grid has " + std::to_string(y) + " rows, header says " + std::to_string(height));
            ++lineNo;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (static_cast<int>(line.size()) != width)
                throw InputError(where(), "row has " + std::to_string(line.size()) + " characters, header says " +
                                              std::to_string(width));
            for (int x = 0; x < width; ++x)
            {
                const char c = line[static_cast<std::size_t>(x)];
                if (c == '#')
                    grid.setBlocked(x, y, true);
                else if (c != '.')
                    throw InputError(where() + ":" + std::to_string(x + 1),
                                     std::string("unknown grid character '") + c + "' (use '.' or '#')");
            }
        }
        while (std::getline(in, line))
        {
            ++lineNo;
            if (!line.empty() && line != "\r")
                throw InputError(where(), "more rows than the header's height " + std::to_string(height));
        }
        return grid;
    }

    OccupancyGrid readAsciiMap(const std::string &path)
    {
        std::istringstream in(readInputFile(path, "map file"));
        return parseAsciiMap(in, path);
    }

    void writeAsciiMap(std::ostream &out, const OccupancyGrid &grid)
    {
        out << "fleet-grid " << grid.width() << ' ' << grid.height() << '\n';
        for (int y = 0; y < grid.height(); ++y)
        {
            for (int x = 0; x < grid.width(); ++x)
                out << (grid.blocked(x, y) ? '#' : '.');
            out << '\n';
        }
    }
}  // namespace fleet
