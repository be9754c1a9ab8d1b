#ifndef FLEET_BENCH_REPORT_PLOTAXES_
#define FLEET_BENCH_REPORT_PLOTAXES_

#include <string>
#include <vector>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace fleet
{
    /** \brief The benchmark plots' page (pixels): its size and the margins around the plot area. */
    constexpr double kPlotWidth = 760, kPlotHeight = 480;
    constexpr double kPlotLeft = 86, kPlotRight = 24, kPlotTop = 56, kPlotBottom = 64;

    /** \brief A vertical value axis over [lo, hi], mapped onto the plot area. */
    struct PlotAxis
    {
        double lo, hi;
        double y(double v) const
        {
            return kPlotTop + (kPlotHeight - kPlotTop - kPlotBottom) * (hi - v) / (hi - lo);
        }
    };

    /** \brief The axis of the finite values of \e samples with 6 % room on both sides (a flat sample gets a unit
        or 10 % margin; no finite value: [0, 1]). */
    PlotAxis valueAxis(const std::vector<std::vector<double>> &samples);

    /** \brief White page, bold \e title, horizontal grid lines with tick labels, the plot area's frame and the
        axis labels. */
    void drawPlotFrame(cairo_t *cr, const PlotAxis &axis, const std::string &title, const std::string &yLabel,
                       const std::string &xLabel);

    /** \brief A round tick step (1, 2 or 5 times a power of ten) giving about five intervals over \e range. */
    double tickStep(double range);

    /** \brief \e v with as many decimals as \e step needs (0 for steps of 1 and more). */
    std::string tickLabel(double v, double step);

    /** \brief Shows \e text centred horizontally on \e x with its baseline at \e y. */
    void centredText(cairo_t *cr, double x, double y, const std::string &text);

    /** \brief \e key with every character but letters, digits, '_' and '-' replaced by '_' (a file name). */
    std::string plotFileKey(const std::string &key);

    /** \brief Creates \e directory (and its parents); InputError naming it when that fails. */
    void createPlotDirectory(const std::string &directory);

    /** \brief Writes \e surface to \e path as PNG and destroys it; InputError naming the file when that fails. */
    void writePlotPng(cairo_surface_t *surface, const std::string &path);
}  // namespace fleet

#endif
