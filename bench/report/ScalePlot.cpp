#include "bench/report/ScalePlot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bench/report/Figure.h"
#include "bench/report/PlotAxes.h"

namespace fleet
{
    void drawScalePlot(const std::string &path, const std::string &title, const std::vector<int> &counts,
                       const std::vector<std::string> &policies, const ScaleSeries &series)
    {
        cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(kPlotWidth),
                                                              static_cast<int>(kPlotHeight));
        cairo_t *cr = cairo_create(surface);
        const PlotAxis axis = valueAxis(series.perPolicy);
        drawPlotFrame(cr, axis, title, series.label, "robots");
        const double slot = (kPlotWidth - kPlotLeft - kPlotRight) / std::max<std::size_t>(1, counts.size());
        const auto x = [&](std::size_t c) { return kPlotLeft + slot * (static_cast<double>(c) + 0.5); };
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (std::size_t c = 0; c < counts.size(); ++c)
            centredText(cr, x(c), kPlotHeight - kPlotBottom + 18, std::to_string(counts[c]));
        for (std::size_t p = 0; p < policies.size() && p < series.perPolicy.size(); ++p)
        {
            double r, g, b;
            robotColour(static_cast<int>(p), r, g, b);
            cairo_set_source_rgb(cr, r, g, b);
            cairo_set_line_width(cr, 2);
            const std::vector<double> &values = series.perPolicy[p];
            bool drawing = false;  // a count without a completed run breaks the line
            for (std::size_t c = 0; c < counts.size() && c < values.size(); ++c)
            {
                if (!std::isfinite(values[c]))
                {
                    drawing = false;
                    continue;
                }
                if (drawing)
                    cairo_line_to(cr, x(c), axis.y(values[c]));
                else
                    cairo_move_to(cr, x(c), axis.y(values[c]));
                drawing = true;
            }
            cairo_stroke(cr);
            for (std::size_t c = 0; c < counts.size() && c < values.size(); ++c)
                if (std::isfinite(values[c]))
                {
                    cairo_arc(cr, x(c), axis.y(values[c]), 4, 0, 2 * M_PI);
                    cairo_fill(cr);
                }
            // Legend, top left inside the plot area.
            const double ly = kPlotTop + 18 + 16 * static_cast<double>(p);
            cairo_rectangle(cr, kPlotLeft + 10, ly - 9, 18, 10);
            cairo_fill(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_move_to(cr, kPlotLeft + 34, ly);
            cairo_show_text(cr, policies[p].c_str());
        }
        cairo_destroy(cr);
        writePlotPng(surface, path);
    }

    std::vector<std::string> writeScalePlots(const std::string &directory, const std::vector<int> &counts,
                                             const std::vector<std::string> &policies,
                                             const std::vector<ScaleSeries> &series, const std::string &subtitle)
    {
        createPlotDirectory(directory);
        std::vector<std::string> paths;
        for (const ScaleSeries &s : series)
        {
            const std::string path =
                (std::filesystem::path(directory) / ("scale_" + plotFileKey(s.key) + ".png")).string();
            drawScalePlot(path, subtitle.empty() ? s.label : s.label + " - " + subtitle, counts, policies, s);
            paths.push_back(path);
        }
        return paths;
    }
}  // namespace fleet
