#ifndef FLEET_CORE_IO_MAPIO_
#define FLEET_CORE_IO_MAPIO_

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "core/Grid.h"

namespace fleet
{
    /** \brief What a map's unknown cells become (a ROS map's pixels between the thresholds, or transparent). */
    enum class UnknownSpace
    {
        Occupied,
        Free
    };

    /** \brief ROS map_server's `mode`: how a pixel's grey level becomes occupancy (see readRosMap()). */
    enum class RosMapMode
    {
        Trinary,
        Scale,
        Raw
    };

    /** \brief How the pixels of a ROS map image are read: map_server's `negate`, `occupied_thresh`,
        `free_thresh` and `mode`, and fleet's rule for the unknown cells. */
    struct PixelRule
    {
        bool negate{false};
        double occupiedThresh{0.65};
        double freeThresh{0.196};
        RosMapMode mode{RosMapMode::Trinary};
        UnknownSpace unknown{UnknownSpace::Occupied};
    };

    /** \brief Metadata that comes with a map. A ROS map_server map is metric: \e resolution metres per cell,
        its lower-left pixel at (originX, originY) in the map frame. */
    struct MapInfo
    {
        bool metric{false};      ///< true for a ROS map (resolution and origin from its YAML)
        double resolution{1.0};  ///< metres per cell (1 for formats without one)
        double originX{0.0};     ///< world position of the lower-left pixel, as in the ROS YAML
        double originY{0.0};
        double originYaw{0.0};
        long long unknownCells{0};  ///< cells that were unknown in the image, made what \e unknown says
        UnknownSpace unknown{UnknownSpace::Occupied};
    };

    /** \brief The cell column (or image row counted from the bottom) holding metric coordinate \e w of an axis
        whose first cell starts at \e origin: floor((w - origin) / resolution), where a quotient within 1e-9 of an
        integer counts as that integer (0.15 m / 0.05 m is cell 3, not 2.9999...). */
    long long metricCellIndex(double w, double origin, double resolution);

    /** \brief The grid cell holding the metric point (wx, wy) of a ROS map of \e height rows: column
        metricCellIndex(wx, originX), row height - 1 - metricCellIndex(wy, originY) (image row 0, the top, is grid
        row 0; the map frame's y axis points up the image). May lie outside the grid. */
    Cell metricCell(const MapInfo &info, int height, double wx, double wy);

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
        `free_thresh`, optional `mode: trinary|scale|raw`) and the image it names: PGM (P2 or P5, 8-bit) or PNG
        (through setPngDecoder(); a colour pixel's grey level is the mean of its red, green and blue). As map_server
       reads it, with grey level v in [0, 255] (255 - v when negate is 1): trinary and scale, occupancy p = (255 - v) /
       255, p > occupied_thresh occupied, p < free_thresh free; between them unknown in trinary mode and occupied
       (partly occupied, not free) in scale mode, where any pixel not opaque (alpha < 255) is unknown; raw, v itself is
       the occupancy in percent (p = v / 100, the same thresholds; v > 100, map_server's -1, is unknown). Unknown cells
       become what \e unknown says; \e info counts them. Image row 0 becomes grid row y = 0. */
    OccupancyGrid readRosMap(const std::string &yamlPath, MapInfo *info = nullptr,
                             UnknownSpace unknown = UnknownSpace::Occupied);
    /** \brief A PGM alone, read by \e rule; \e unknownCells (if given) receives the number of unknown pixels. */
    OccupancyGrid readPgm(const std::string &path, const PixelRule &rule = {}, long long *unknownCells = nullptr);
    /** \brief The same for a PGM's \e bytes; \e name is used in messages. */
    OccupancyGrid parsePgm(const std::string &bytes, const std::string &name, const PixelRule &rule = {},
                           long long *unknownCells = nullptr);
    /** \brief An 8-bit image as a PNG decoder hands it over: row-major grey levels (a colour pixel's mean of red,
        green and blue) and alpha (255 = opaque). */
    struct GreyImage
    {
        int width{0};
        int height{0};
        std::vector<std::uint8_t> grey;
        std::vector<std::uint8_t> alpha;
    };
    /** \brief Decodes a PNG's \e bytes; throws InputError naming \e name when they are not a readable PNG. */
    using PngDecoder = GreyImage (*)(const std::string &bytes, const std::string &name);
    /** \brief Sets the PNG decoder: a program that links cairo installs it (the fleet command installs
        cli::decodePngWithCairo), so that core, and the planners built on it, need no image library. Without one a
        PNG image is an InputError saying so. */
    void setPngDecoder(PngDecoder decoder);

    /** \brief A PNG alone, decoded by the installed decoder and read by \e rule. */
    OccupancyGrid readPng(const std::string &path, const PixelRule &rule = {}, long long *unknownCells = nullptr);
    /** \brief The same for a PNG's \e bytes; \e name is used in messages. */
    OccupancyGrid parsePng(const std::string &bytes, const std::string &name, const PixelRule &rule = {},
                           long long *unknownCells = nullptr);

    /** \brief Any of the above by extension: `.map` MovingAI, `.yaml`/`.yml` ROS (\e unknown applies), `.grid`/`.txt`
        ASCII, `.pgm`/`.png` an image alone. */
    OccupancyGrid readMap(const std::string &path, MapInfo *info = nullptr,
                          UnknownSpace unknown = UnknownSpace::Occupied);
    /** \brief Planning cells of \e factor x \e factor cells of \e fine, counted from the lower-left cell (grid row
        height - 1, column 0) so that a ROS map's origin stays the lower-left corner of the coarse grid: a coarse
        cell is blocked when any fine cell in it is blocked, or when it reaches past the top or right edge of
        \e fine (the part outside is unknown). factor 1 returns \e fine. */
    OccupancyGrid coarsenGrid(const OccupancyGrid &fine, int factor);
    /** \brief The fine cells per planning cell of side \e cellSize metres on a map of \e resolution metres per
        cell: cellSize / resolution when it is a whole number (within 1e-9) from 1 to kMaxMapSide, else 0. */
    int cellSizeFactor(double cellSize, double resolution);

    /** \brief true when \e path names a ROS map YAML (`.yaml`/`.yml`), the one metric format. */
    bool isRosMapPath(const std::string &path);
}  // namespace fleet

#endif
