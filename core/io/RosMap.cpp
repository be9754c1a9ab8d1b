#include <yaml-cpp/yaml.h>

#include <cctype>
#include <iterator>
#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/io/MapIO.h"
#include "core/io/YamlFields.h"

namespace fleet
{
    namespace
    {
        /** Reads one PGM header token, skipping whitespace and '#' comments. */
        std::string pgmToken(const std::string &bytes, std::size_t &pos)
        {
            while (pos < bytes.size())
            {
                if (bytes[pos] == '#')
                {
                    while (pos < bytes.size() && bytes[pos] != '\n')
                        ++pos;
                }
                else if (std::isspace(static_cast<unsigned char>(bytes[pos])))
                    ++pos;
                else
                    break;
            }
            const std::size_t start = pos;
            while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos])) && bytes[pos] != '#')
                ++pos;
            return bytes.substr(start, pos - start);
        }

        long long pgmNumber(const std::string &bytes, std::size_t &pos, const std::string &path, const char *what)
        {
            const std::string tok = pgmToken(bytes, pos);
            if (tok.empty() || tok.find_first_not_of("0123456789") != std::string::npos || tok.size() > 9)
                throw InputError(path, std::string("PGM header: bad ") + what + " '" + tok + "'");
            return std::stoll(tok);
        }
    }  // namespace

    OccupancyGrid readPgm(const std::string &path, bool negate, double occupiedThresh, double freeThresh)
    {
        return parsePgm(readInputFile(path, "PGM image"), path, negate, occupiedThresh, freeThresh);
    }

    OccupancyGrid parsePgm(const std::string &bytes, const std::string &path, bool negate, double occupiedThresh,
                           double freeThresh)
    {
        std::size_t pos = 0;
        const std::string magic = pgmToken(bytes, pos);
        if (magic != "P5" && magic != "P2")
            throw InputError(path, "not a PGM image (magic '" + magic + "', expected P5 or P2)");
        const long long w = pgmNumber(bytes, pos, path, "width");
        const long long h = pgmNumber(bytes, pos, path, "height");
        const long long maxval = pgmNumber(bytes, pos, path, "maxval");
        if (w <= 0 || h <= 0 || w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells)
            throw InputError(path, "PGM header: absurd dimensions " + std::to_string(w) + " x " + std::to_string(h));
        if (maxval <= 0 || maxval > 255)
            throw InputError(path, "PGM header: maxval " + std::to_string(maxval) + " unsupported (8-bit only)");
        OccupancyGrid grid(static_cast<int>(w), static_cast<int>(h));
        const std::size_t count = static_cast<std::size_t>(w * h);
        auto classify = [&](long long value, std::size_t i)
        {
            const double v = static_cast<double>(value) / static_cast<double>(maxval);
            const double p = negate ? v : 1.0 - v;
            const bool isFree = p < freeThresh;
            (void)occupiedThresh;  // occupied (p > occupied_thresh) and unknown are both blocked
            if (!isFree)
                grid.setBlocked(static_cast<int>(i % static_cast<std::size_t>(w)),
                                static_cast<int>(i / static_cast<std::size_t>(w)), true);
        };
        if (magic == "P5")
        {
            ++pos;  // exactly one whitespace byte after maxval
            if (bytes.size() < pos + count)
                throw InputError(path, "PGM truncated: " + std::to_string(bytes.size() > pos ? bytes.size() - pos : 0) +
                                           " pixel bytes, header says " + std::to_string(count));
            if (bytes.size() > pos + count)
                throw InputError(path, "PGM has " + std::to_string(bytes.size() - pos - count) + " bytes beyond the " +
                                           std::to_string(w) + " x " + std::to_string(h) + " pixels of its header");
            for (std::size_t i = 0; i < count; ++i)
                classify(static_cast<unsigned char>(bytes[pos + i]), i);
        }
        else
        {
            for (std::size_t i = 0; i < count; ++i)
            {
                const std::string tok = pgmToken(bytes, pos);
                if (tok.empty())
                    throw InputError(
                        path, "PGM truncated: " + std::to_string(i) + " pixels, header says " + std::to_string(count));
                if (tok.find_first_not_of("0123456789") != std::string::npos || tok.size() > 5 ||
                    std::stoll(tok) > maxval)
                    throw InputError(path, "PGM pixel " + std::to_string(i) + ": bad value '" + tok + "'");
                classify(std::stoll(tok), i);
            }
            if (!pgmToken(bytes, pos).empty())
                throw InputError(path, "PGM has more pixels than its header's " + std::to_string(count));
        }
        return grid;
    }

    OccupancyGrid readRosMap(const std::string &yamlPath, MapInfo *info)
    {
        const YAML::Node root = loadYaml(yamlPath, yamlPath);
        const YamlFields f(yamlPath);
        if (!root.IsMap())
            f.fail(root, "", "expected a YAML mapping with 'image', 'resolution', 'origin', ...");
        std::string image = f.string(f.child(root, "image", "image", true), "image");
        if (image.empty())
            f.fail(root["image"], "image", "expected the PGM file's name, got nothing");
        MapInfo meta;
        meta.resolution = f.number(f.child(root, "resolution", "resolution", true), "resolution", kMinMapResolution,
                                   kMaxMapResolution);
        const auto origin =
            f.numbers(f.child(root, "origin", "origin", true), "origin", 3, -kMaxMapOrigin, kMaxMapOrigin);
        meta.originX = origin[0];
        meta.originY = origin[1];
        meta.originYaw = origin[2];
        const bool negate = f.integer(root, "negate", "negate", 0, 0, 1) == 1;
        const double occ = f.number(root, "occupied_thresh", "occupied_thresh", 0.65, 0.0, 1.0);
        const double fre = f.number(root, "free_thresh", "free_thresh", 0.196, 0.0, 1.0);
        if (fre > occ)
            f.fail(root, "free_thresh", "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
        if (const YAML::Node mode = f.child(root, "mode", "mode", false); mode.IsDefined())
            f.choice(mode, "mode", {"trinary", "scale"});
        if (image[0] != '/')
        {
            const auto slash = yamlPath.find_last_of('/');
            if (slash != std::string::npos)
                image = yamlPath.substr(0, slash + 1) + image;
        }
        if (info)
            *info = meta;
        return readPgm(image, negate, occ, fre);
    }

    OccupancyGrid readMap(const std::string &path, MapInfo *info)
    {
        auto endsWith = [&](const std::string &s)
        { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
        if (info)
            *info = MapInfo{};
        if (endsWith(".map"))
            return readMovingAiMap(path);
        if (endsWith(".yaml") || endsWith(".yml"))
            return readRosMap(path, info);
        if (endsWith(".grid") || endsWith(".txt"))
            return readAsciiMap(path);
        if (endsWith(".pgm"))
            return readPgm(path, false, 0.65, 0.196);
        throw InputError(path, "unknown map format (expected .map, .yaml, .grid, .txt or .pgm)");
    }
}  // namespace fleet
