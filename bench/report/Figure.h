#ifndef FLEET_BENCH_REPORT_FIGURE_
#define FLEET_BENCH_REPORT_FIGURE_

#include <functional>
#include <string>

#include "core/Episode.h"
#include "core/World.h"

typedef struct _cairo cairo_t;

namespace fleet
{
    /** \brief Extra layers a policy draws on top of the map (region graph, region paths), in cell units: the
        transform maps cell coordinates to pixels already. */
    using FigureOverlay = std::function<void(cairo_t *cr)>;

    /** \brief Draws an episode like the paper's Fig. 1-2 into a PNG: obstacles, the inflation margin (free in G,
        blocked in G~), the spawn zone, tasks (marker area by utility, colour by outcome), robot starts, every
        planned path (dashed) and the executed trajectories (solid), LiDAR end points and 95% covariance
        ellipses of the final beliefs, and a legend. Throws InputError if the file cannot be written. */
    void drawEpisodeFigure(const std::string &path, const World &world, const EpisodeResult &result,
                           const std::string &title, const FigureOverlay &overlay = {});

    /** \brief Colour of robot \e i (a fixed palette, cycled). */
    void robotColour(int i, double &r, double &g, double &b);
}  // namespace fleet

#endif
