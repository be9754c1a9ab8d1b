#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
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

        enum class Pixel
        {
            Free,
            Occupied,
            Unknown
        };

        /** map_server's reading of one pixel: grey level \e v in [0, 255], \e opaque false for a transparent
            pixel (MapIO.h, readRosMap()). */
        Pixel classify(double v, bool opaque, const PixelRule &rule)
        {
            if (rule.negate)
                v = 255.0 - v;
            if (rule.mode == RosMapMode::Raw)
            {
                if (v > 100.0)
                    return Pixel::Unknown;
                const double p = v / 100.0;
                return p > rule.occupiedThresh ? Pixel::Occupied : p < rule.freeThresh ? Pixel::Free : Pixel::Occupied;
            }
            if (rule.mode == RosMapMode::Scale && !opaque)
                return Pixel::Unknown;
            const double p = (255.0 - v) / 255.0;
            if (p > rule.occupiedThresh)
                return Pixel::Occupied;
            if (p < rule.freeThresh)
                return Pixel::Free;
            return rule.mode == RosMapMode::Trinary ? Pixel::Unknown : Pixel::Occupied;
        }

        /** Writes pixel \e i of a \e width wide image into \e grid by \e rule, counting unknown pixels. */
        void setPixel(OccupancyGrid &grid, std::size_t i, double v, bool opaque, const PixelRule &rule,
                      long long &unknown)
        {
            Pixel px = classify(v, opaque, rule);
            if (px == Pixel::Unknown)
            {
                ++unknown;
                px = rule.unknown == UnknownSpace::Free ? Pixel::Free : Pixel::Occupied;
            }
            if (px == Pixel::Occupied)
            {
                const auto w = static_cast<std::size_t>(grid.width());
                grid.setBlocked(static_cast<int>(i % w), static_cast<int>(i / w), true);
            }
        }

        void checkDimensions(long long w, long long h, const std::string &path, const char *what)
        {
            if (w <= 0 || h <= 0 || w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells)
                throw InputError(
                    path, std::string(what) + ": absurd dimensions " + std::to_string(w) + " x " + std::to_string(h));
        }

        PngDecoder pngDecoder = nullptr;
    }  // namespace

    long long metricCellIndex(double w, double origin, double resolution)
    {
        double q = (w - origin) / resolution;
        if (std::abs(q - std::round(q)) < 1e-9)
            q = std::round(q);
        return static_cast<long long>(std::floor(q));
    }

    Cell metricCell(const MapInfo &info, int height, double wx, double wy)
    {
        const long long col = metricCellIndex(wx, info.originX, info.resolution);
        const long long row = height - 1 - metricCellIndex(wy, info.originY, info.resolution);
        auto clampInt = [](long long v)
        { return static_cast<int>(std::max<long long>(-1, std::min<long long>(v, kMaxMapSide))); };
        return {clampInt(col), clampInt(row)};
    }

    OccupancyGrid readPgm(const std::string &path, const PixelRule &rule, long long *unknownCells)
    {
        return parsePgm(readInputFile(path, "PGM image"), path, rule, unknownCells);
    }

    OccupancyGrid parsePgm(const std::string &bytes, const std::string &path, const PixelRule &rule,
                           long long *unknownCells)
    {
        std::size_t pos = 0;
        const std::string magic = pgmToken(bytes, pos);
        if (magic != "P5" && magic != "P2")
            throw InputError(path, "not a PGM image (magic '" + magic + "', expected P5 or P2)");
        const long long w = pgmNumber(bytes, pos, path, "width");
        const long long h = pgmNumber(bytes, pos, path, "height");
        const long long maxval = pgmNumber(bytes, pos, path, "maxval");
        checkDimensions(w, h, path, "PGM header");
        if (maxval <= 0 || maxval > 255)
            throw InputError(path, "PGM header: maxval " + std::to_string(maxval) + " unsupported (8-bit only)");
        OccupancyGrid grid(static_cast<int>(w), static_cast<int>(h));
        const std::size_t count = static_cast<std::size_t>(w * h);
        long long unknown = 0;
        auto classify = [&](long long value, std::size_t i)
        { setPixel(grid, i, 255.0 * static_cast<double>(value) / static_cast<double>(maxval), true, rule, unknown); };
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
        if (unknownCells)
            *unknownCells = unknown;
        return grid;
    }

    OccupancyGrid readPng(const std::string &path, const PixelRule &rule, long long *unknownCells)
    {
        return parsePng(readInputFile(path, "PNG image"), path, rule, unknownCells);
    }

    void setPngDecoder(PngDecoder decoder)
    {
        pngDecoder = decoder;
    }

    OccupancyGrid parsePng(const std::string &bytes, const std::string &path, const PixelRule &rule,
                           long long *unknownCells)
    {
        // The header's size first: a decoder would allocate the whole image of a small file claiming a huge one.
        if (bytes.size() >= 24 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0 && bytes.compare(12, 4, "IHDR") == 0)
        {
            auto be32 = [&](std::size_t at)
            {
                long long v = 0;
                for (std::size_t k = 0; k < 4; ++k)
                    v = v * 256 + static_cast<unsigned char>(bytes[at + k]);
                return v;
            };
            checkDimensions(be32(16), be32(20), path, "PNG header");
        }
        if (!pngDecoder)
            throw InputError(path,
                             "PNG images are decoded through cairo, which this program does not link (the "
                             "fleet command does; or convert the image to PGM)");
        const GreyImage image = pngDecoder(bytes, path);
        checkDimensions(image.width, image.height, path, "PNG image");
        const std::size_t count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
        if (image.grey.size() != count || image.alpha.size() != count)
            throw InputError(path, "PNG decoder returned " + std::to_string(image.grey.size()) + " pixels for " +
                                       std::to_string(image.width) + " x " + std::to_string(image.height));
        OccupancyGrid grid(image.width, image.height);
        long long unknown = 0;
        for (std::size_t i = 0; i < count; ++i)
            setPixel(grid, i, image.grey[i], image.alpha[i] == 255, rule, unknown);
        if (unknownCells)
            *unknownCells = unknown;
        return grid;
    }

    OccupancyGrid readRosMap(const std::string &yamlPath, MapInfo *info, UnknownSpace unknown)
    {
        const YAML::Node root = loadYaml(yamlPath, yamlPath);
        const YamlFields f(yamlPath);
        if (!root.IsMap())
            f.fail(root, "", "expected a YAML mapping with 'image', 'resolution', 'origin', ...");
        std::string image = f.string(f.child(root, "image", "image", true), "image");
        if (image.empty())
            f.fail(root["image"], "image", "expected the image file's name (PGM or PNG), got nothing");
        MapInfo meta;
        meta.metric = true;
        meta.unknown = unknown;
        meta.resolution = f.number(f.child(root, "resolution", "resolution", true), "resolution", kMinMapResolution,
                                   kMaxMapResolution);
        const auto origin =
            f.numbers(f.child(root, "origin", "origin", true), "origin", 3, -kMaxMapOrigin, kMaxMapOrigin);
        meta.originX = origin[0];
        meta.originY = origin[1];
        meta.originYaw = origin[2];
        PixelRule rule;
        rule.unknown = unknown;
        rule.negate = f.integer(root, "negate", "negate", 0, 0, 1) == 1;
        rule.occupiedThresh = f.number(root, "occupied_thresh", "occupied_thresh", 0.65, 0.0, 1.0);
        rule.freeThresh = f.number(root, "free_thresh", "free_thresh", 0.196, 0.0, 1.0);
        if (rule.freeThresh > rule.occupiedThresh)
            f.fail(root, "free_thresh", "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
        if (const YAML::Node mode = f.child(root, "mode", "mode", false); mode.IsDefined())
            rule.mode = f.choice<RosMapMode>(
                mode, "mode",
                {{"trinary", RosMapMode::Trinary}, {"scale", RosMapMode::Scale}, {"raw", RosMapMode::Raw}});
        if (image[0] != '/')
        {
            const auto slash = yamlPath.find_last_of('/');
            if (slash != std::string::npos)
                image = yamlPath.substr(0, slash + 1) + image;
        }
        auto endsWith = [&](const char *ext)
        {
            const std::size_t n = std::strlen(ext);
            if (image.size() < n)
                return false;
            for (std::size_t i = 0; i < n; ++i)
                if (std::tolower(static_cast<unsigned char>(image[image.size() - n + i])) != ext[i])
                    return false;
            return true;
        };
        OccupancyGrid grid =
            endsWith(".png") ? readPng(image, rule, &meta.unknownCells) : readPgm(image, rule, &meta.unknownCells);
        if (info)
            *info = meta;
        return grid;
    }

    OccupancyGrid coarsenGrid(const OccupancyGrid &fine, int factor)
    {
        if (factor <= 1)
            return fine;
        const int w = (fine.width() + factor - 1) / factor;
        const int h = (fine.height() + factor - 1) / factor;
        OccupancyGrid coarse(w, h);
        for (int cy = 0; cy < h; ++cy)
            for (int cx = 0; cx < w; ++cx)
            {
                bool blocked = false;
                // Coarse row cy counted from the top covers fine rows counted from the bottom.
                const int fromBottom = (h - 1 - cy) * factor;
                for (int dy = 0; dy < factor && !blocked; ++dy)
                    for (int dx = 0; dx < factor && !blocked; ++dx)
                    {
                        const int fx = cx * factor + dx;
                        const int fy = fine.height() - 1 - (fromBottom + dy);
                        blocked = !fine.inBounds(fx, fy) || fine.blocked(fx, fy);
                    }
                coarse.setBlocked(cx, cy, blocked);
            }
        return coarse;
    }

    int cellSizeFactor(double cellSize, double resolution)
    {
        const double q = cellSize / resolution;
        const double k = std::round(q);
        if (!(k >= 1.0) || std::abs(q - k) > 1e-9 * std::max(1.0, k) || k > kMaxMapSide)
            return 0;
        return static_cast<int>(k);
    }

    bool isRosMapPath(const std::string &path)
    {
        auto endsWith = [&](const std::string &s)
        { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
        return endsWith(".yaml") || endsWith(".yml");
    }

    OccupancyGrid readMap(const std::string &path, MapInfo *info, UnknownSpace unknown)
    {
        auto endsWith = [&](const std::string &s)
        { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
        if (info)
            *info = MapInfo{};
        if (endsWith(".map"))
            return readMovingAiMap(path);
        if (isRosMapPath(path))
            return readRosMap(path, info, unknown);
        if (endsWith(".grid") || endsWith(".txt"))
            return readAsciiMap(path);
        if (endsWith(".pgm"))
            return readPgm(path);
        if (endsWith(".png"))
            return readPng(path);
        throw InputError(path, "unknown map format (expected .map, .yaml, .grid, .txt, .pgm or .png)");
    }
}  // namespace fleet
