#ifndef FLEET_BENCH_REPORT_REPLAYDATA_
#define FLEET_BENCH_REPORT_REPLAYDATA_

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Grid.h"

/** \file The data format of the replay viewer (bench/report/replay/viewer.html, docs/replay.md), shared by the
    episode replay (Replay.h) and the MAPF replay (MapfReplay.h). */

namespace fleet
{
    namespace replay
    {
        /** Values per robot per frame: x, y, theta, belief x, belief y, ellipse semi-axes a and b, ellipse
            angle, activity, task. Positions are stored as int16 at a scale that fits the map. */
        constexpr int kFields = 10;
        constexpr double kAngleScale = 10000.0;
        constexpr double kAxisScale = 1000.0;

        /** \brief Base64 of the little-endian bytes of int16 values, whatever the host order. */
        std::string base64Int16(const std::vector<std::int16_t> &values);
        /** \brief \e v rounded and clamped to [-32767, 32767]. */
        std::int16_t clamp16(double v);
        /** \brief The position scale: as fine as 1/100 cell, coarser when the map is too large for int16. */
        double positionScale(int width, int height);
        /** \brief \e v rounded to 3 decimals. */
        double round3(double v);
        /** \brief The map's size and cells (0 free, 1 obstacle, 2 inflation margin: free in \e grid, blocked in
            \e planning when given), base64. */
        nlohmann::ordered_json mapJson(const OccupancyGrid &grid, const OccupancyGrid *planning);
        /** \brief Inserts \e data into the viewer and writes the file; "</" is escaped so the JSON cannot close
            its script element. Throws InputError("--replay", ...) when \e path cannot be written. */
        void writeViewer(const std::string &path, const nlohmann::ordered_json &data);
    }  // namespace replay
}  // namespace fleet

#endif
