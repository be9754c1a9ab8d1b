#include "bench/report/BoxPlot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "bench/report/Figure.h"
#include "bench/report/PlotAxes.h"
#include "core/Error.h"

namespace fleet
{
    namespace
    {
        double quantile(const std::vector<double> &sorted, double p)
        {
            const double rank = p * static_cast<double>(sorted.size() - 1);
            const auto below = static_cast<std::size_t>(std::floor(rank));
            const std::size_t above = std::min(below + 1, sorted.size() - 1);
            return sorted[below] + (rank - static_cast<double>(below)) * (sorted[above] - sorted[below]);
        }

        void drawBox(cairo_t *cr, const PlotAxis &axis, double x, double half, const BoxStats &b, int colour)
        {
            double r, g, bl;
            robotColour(colour, r, g, bl);
            cairo_set_line_width(cr, 1.5);
            cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
            for (const auto &seg : {std::make_pair(b.whiskerLow, b.q1), std::make_pair(b.q3, b.whiskerHigh)})
            {
                cairo_move_to(cr, x, axis.y(seg.first));
                cairo_line_to(cr, x, axis.y(seg.second));
                cairo_stroke(cr);
            }
            for (double w : {b.whiskerLow, b.whiskerHigh})
            {
                cairo_move_to(cr, x - half / 2, axis.y(w));
                cairo_line_to(cr, x + half / 2, axis.y(w));
                cairo_stroke(cr);
            }
            const double boxTop = axis.y(b.q3), boxBottom = axis.y(b.q1);
            cairo_rectangle(cr, x - half, boxTop, 2 * half, std::max(1.0, boxBottom - boxTop));
            cairo_set_source_rgba(cr, r, g, bl, 0.45);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, r * 0.6, g * 0.6, bl * 0.6);
            cairo_stroke(cr);
            cairo_set_line_width(cr, 2.5);
            cairo_move_to(cr, x - half, axis.y(b.median));
            cairo_line_to(cr, x + half, axis.y(b.median));
            cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);  // the mean as a diamond
            const double my = axis.y(b.mean);
            cairo_move_to(cr, x, my - 5);
            cairo_line_to(cr, x + 5, my);
            cairo_line_to(cr, x, my + 5);
            cairo_line_to(cr, x - 5, my);
            cairo_close_path(cr);
            cairo_fill(cr);
            for (double o : b.outliers)
            {
                cairo_new_path(cr);
                cairo_arc(cr, x, axis.y(o), 3, 0, 2 * M_PI);
                cairo_stroke(cr);
            }
        }

    }  // namespace

    BoxStats boxStats(std::vector<double> values)
    {
        BoxStats b;
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                     values.end());
        b.n = static_cast<int>(values.size());
        if (values.empty())
            return b;
        std::sort(values.begin(), values.end());
        b.q1 = quantile(values, 0.25);
        b.median = quantile(values, 0.5);
        b.q3 = quantile(values, 0.75);
        const double iqr = b.q3 - b.q1, lowFence = b.q1 - 1.5 * iqr, highFence = b.q3 + 1.5 * iqr;
        b.whiskerLow = b.q1;
        b.whiskerHigh = b.q3;
        double sum = 0.0;
        for (double v : values)
        {
            sum += v;
            if (v < lowFence || v > highFence)
                b.outliers.push_back(v);
            else
            {
                b.whiskerLow = std::min(b.whiskerLow, v);
                b.whiskerHigh = std::max(b.whiskerHigh, v);
            }
        }
        b.mean = sum / b.n;
        return b;
    }

    void drawBoxPlot(const std::string &path, const std::string &title, const std::string &yLabel,
                     const std::vector<std::string> &policies, const std::vector<std::vector<double>> &samples)
    {
        cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(kPlotWidth),
                                                              static_cast<int>(kPlotHeight));
        cairo_t *cr = cairo_create(surface);
        const PlotAxis axis = valueAxis(samples);
        drawPlotFrame(cr, axis, title, yLabel, "policy");
        const double slot = (kPlotWidth - kPlotLeft - kPlotRight) / std::max<std::size_t>(1, policies.size());
        for (std::size_t p = 0; p < policies.size(); ++p)
        {
            const double x = kPlotLeft + slot * (static_cast<double>(p) + 0.5);
            const BoxStats b = boxStats(p < samples.size() ? samples[p] : std::vector<double>{});
            cairo_set_font_size(cr, 12);
            cairo_set_source_rgb(cr, 0, 0, 0);
            centredText(cr, x, kPlotHeight - kPlotBottom + 18, policies[p] + " (n=" + std::to_string(b.n) + ")");
            if (b.n == 0)
                centredText(cr, x, (kPlotTop + kPlotHeight - kPlotBottom) / 2, "no completed runs");
            else
                drawBox(cr, axis, x, std::min(40.0, slot * 0.3), b, static_cast<int>(p));
        }
        cairo_destroy(cr);
        writePlotPng(surface, path);
    }

    std::vector<std::string> writeBoxPlots(const std::string &directory, const std::vector<std::string> &policies,
                                           const std::vector<MetricSamples> &rows, const std::string &subtitle)
    {
        createPlotDirectory(directory);
        std::vector<std::string> paths;
        for (const MetricSamples &row : rows)
        {
            const std::string path = (std::filesystem::path(directory) / (plotFileKey(row.key) + ".png")).string();
            const std::string title = subtitle.empty() ? row.label : row.label + " - " + subtitle;
            drawBoxPlot(path, title, row.unit.empty() ? row.label : row.label + " (" + row.unit + ")", policies,
                        row.perPolicy);
            paths.push_back(path);
        }
        return paths;
    }
}  // namespace fleet
