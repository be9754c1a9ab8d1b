#ifndef FLEET_BENCH_REPORT_FIGURE_
#define FLEET_BENCH_REPORT_FIGURE_

#include <functional>
#include <string>
#include <vector>

#include "core/Episode.h"
#include "core/World.h"

typedef struct _cairo cairo_t;

namespace fleet
{
    /** \brief One legend row: a swatch (box, disc, dashed line, line or wide band) in a colour, and its label. */
    struct FigureLegendEntry
    {
        enum Kind
        {
            Box,
            Disc,
            Dashed,
            Line,
            Band
        };
        std::string label;
        double r{0}, g{0}, b{0}, a{1};
        Kind kind{Box};
    };

    /** \brief Extra layers a policy draws on top of the map (region graph, region paths), and their legend rows.
        \e draw works in cell units (the transform maps cell coordinates to pixels already); \e pixel is the size
        of one output pixel in cells, for line widths and markers that must stay visible on large maps. */
    struct FigureOverlay
    {
        std::function<void(cairo_t *cr, double pixel)> draw;
        std::vector<FigureLegendEntry> legend;
    };

    /** \brief Throws InputError naming \e path unless its extension is .png, .svg or .pdf (the figure formats). */
    void checkFigurePath(const std::string &path);

    /** \brief Creates a \e width x \e height canvas in the format of \e path's extension (PNG, SVG or PDF), paints
        it white, calls \e draw and writes the file; throws InputError when the format is unknown or the file
        cannot be written. */
    void renderFigure(const std::string &path, int width, int height, const std::function<void(cairo_t *)> &draw);

    /** \brief Draws an episode like the paper's Fig. 1-2 into a PNG, SVG or PDF (by the extension): obstacles, the
       inflation margin (free in G, blocked in G~), the spawn zone, tasks (marker area by utility, colour by outcome),
       robot starts, every planned path (dashed) and the executed trajectories (solid), LiDAR end points and 95%
       covariance ellipses of the final beliefs, axes in cells with a scale bar, the simulated time, and a legend of
       every drawn element. Markers and lines keep a minimum size in pixels, so large maps stay legible. Throws
        InputError if the format is unknown or the file cannot be written. */
    void drawEpisodeFigure(const std::string &path, const World &world, const EpisodeResult &result,
                           const std::string &title, const FigureOverlay &overlay = {});

    /** \brief Colour of robot \e i (a fixed palette, cycled). */
    void robotColour(int i, double &r, double &g, double &b);
}  // namespace fleet

#endif
