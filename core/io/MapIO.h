#ifndef FLEET_CORE_IO_MAPIO_
#define FLEET_CORE_IO_MAPIO_

#include <istream>
#include <string>

#include "core/Grid.h"

namespace fleet
{
    /** \brief Metadata that comes with a ROS map_server map. */
    struct MapInfo
    {
        double resolution{1.0};  ///< metres per cell (1 for formats without one)
        double originX{0.0};     ///< world position of the lower-left pixel, as in the ROS YAML
        double originY{0.0};
        double originYaw{0.0};
    };

    /** \brief Largest accepted side and cell count of any map (4,000,000 cells: 2000 x 2000, or a 20000 x 200
        corridor). A map at the bound runs: `fleet run --map` on an empty 2000 x 2000 map takes about 3 s and
        220 MB for 100 steps (docs/scenario.md, "Ranges"); beyond it the distance fields the episode computes
        per task and robot make set-up take minutes. */
    constexpr int kMaxMapSide = 20000;
    constexpr long long kMaxMapCells = 4'000'000LL;
    /** \brief Accepted ROS map resolution (metres per cell) and origin coordinates (metres; the yaw in radians
        within the same bound). */
    constexpr double kMinMapResolution = 1e-4;
    constexpr double kMaxMapResolution = 100.0;
    constexpr double kMaxMapOrigin = 1e6;

    /** \brief MovingAI `.map` (header `type octile`, `height H`, `width W`, `map`, then H rows of W chars).
        `.`, `G`, `S` are free; `@`, `O`, `T`, `W` blocked; anything else is an error naming line and column.
        \e name is used in messages. Throws InputError. */
    OccupancyGrid parseMovingAiMap(std::istream &in, const std::string &name);
    OccupancyGrid readMovingAiMap(const std::string &path);

    /** \brief fleet's plain ASCII grid: `#` comment lines, a line `fleet-grid WIDTH HEIGHT`, then HEIGHT rows
        of WIDTH characters, `.` free and `#` blocked. Throws InputError. */
    OccupancyGrid parseAsciiMap(std::istream &in, const std::string &name);
    OccupancyGrid readAsciiMap(const std::string &path);
    void writeAsciiMap(std::ostream &out, const OccupancyGrid &grid);

    /** \brief ROS map_server map: a YAML file (`image`, `resolution`, `origin`, `negate`, `occupied_thresh`,
        `free_thresh`, optional `mode: trinary|scale`) and the PGM it names (P2 or P5, 8-bit). A pixel's
        occupancy is p = (255 - v) / 255 (or v / 255 when negate is 1); p > occupied_thresh is blocked,
        p < free_thresh free, anything between (unknown) blocked. Image row 0 becomes grid row y = 0. */
    OccupancyGrid readRosMap(const std::string &yamlPath, MapInfo *info = nullptr);
    /** \brief A PGM alone, thresholded as above. */
    OccupancyGrid readPgm(const std::string &path, bool negate, double occupiedThresh, double freeThresh);
    /** \brief The same for a PGM's \e bytes; \e name is used in messages. */
    OccupancyGrid parsePgm(const std::string &bytes, const std::string &name, bool negate, double occupiedThresh,
                           double freeThresh);

    /** \brief Any of the above by extension: `.map` MovingAI, `.yaml`/`.yml` ROS, `.grid`/`.txt` ASCII. */
    OccupancyGrid readMap(const std::string &path, MapInfo *info = nullptr);
}  // namespace fleet

#endif
