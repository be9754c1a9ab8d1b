#include "bench/report/ReplayData.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/cli/Output.h"

namespace fleet
{
    const std::string &replayViewerTemplate();  // generated from bench/report/replay/viewer.html

    namespace replay
    {
        namespace
        {
            std::string base64(const void *data, std::size_t bytes)
            {
                static const char *alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
                const auto *p = static_cast<const unsigned char *>(data);
                std::string out;
                out.reserve((bytes + 2) / 3 * 4);
                for (std::size_t i = 0; i < bytes; i += 3)
                {
                    const unsigned v =
                        (p[i] << 16) | ((i + 1 < bytes ? p[i + 1] : 0) << 8) | (i + 2 < bytes ? p[i + 2] : 0);
                    out += alphabet[(v >> 18) & 63];
                    out += alphabet[(v >> 12) & 63];
                    out += i + 1 < bytes ? alphabet[(v >> 6) & 63] : '=';
                    out += i + 2 < bytes ? alphabet[v & 63] : '=';
                }
                return out;
            }
        }  // namespace

        std::string base64Int16(const std::vector<std::int16_t> &values)
        {
            std::vector<unsigned char> bytes(values.size() * 2);
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                const auto u = static_cast<std::uint16_t>(values[i]);
                bytes[2 * i] = static_cast<unsigned char>(u & 0xff);
                bytes[2 * i + 1] = static_cast<unsigned char>(u >> 8);
            }
            return base64(bytes.data(), bytes.size());
        }

        std::int16_t clamp16(double v)
        {
            return static_cast<std::int16_t>(std::lround(std::clamp(v, -32767.0, 32767.0)));
        }

        double positionScale(int width, int height)
        {
            return std::min(100.0, std::floor(32000.0 / std::max({width, height, 1})));
        }

        double round3(double v)
        {
            return std::round(v * 1000.0) / 1000.0;
        }

        nlohmann::ordered_json mapJson(const OccupancyGrid &grid, const OccupancyGrid *planning)
        {
            // 0 free, 1 obstacle, 2 inflation margin (free in G, blocked in the planning grid)
            std::vector<unsigned char> cells(static_cast<std::size_t>(grid.cellCount()));
            for (int y = 0; y < grid.height(); ++y)
                for (int x = 0; x < grid.width(); ++x)
                    cells[static_cast<std::size_t>(grid.index(x, y))] =
                        grid.blocked(x, y) ? 1 : (planning && planning->blocked(x, y) ? 2 : 0);
            return {{"width", grid.width()}, {"height", grid.height()}, {"cells", base64(cells.data(), cells.size())}};
        }

        void writeViewer(const std::string &path, const nlohmann::ordered_json &data)
        {
            std::string json = data.dump();
            std::string safe;
            safe.reserve(json.size());
            for (std::size_t i = 0; i < json.size(); ++i)
            {
                safe += json[i];
                if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/')
                    safe += '\\';
            }
            const std::string &viewer = replayViewerTemplate();
            const std::string marker = "\"@FLEET_REPLAY_DATA@\"";
            const std::size_t at = viewer.find(marker);
            if (at == std::string::npos)
                throw std::logic_error("replay viewer template has no data marker");
            cli::OutputFile(path, "--replay").write(viewer.substr(0, at) + safe + viewer.substr(at + marker.size()));
        }

    }  // namespace replay
}  // namespace fleet
