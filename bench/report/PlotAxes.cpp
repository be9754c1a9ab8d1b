#include "bench/report/PlotAxes.h"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/Error.h"

namespace fleet
{
    PlotAxis valueAxis(const std::vector<std::vector<double>> &samples)
    {
        double lo = INFINITY, hi = -INFINITY;
        for (const auto &s : samples)
            for (double v : s)
                if (std::isfinite(v))
                    lo = std::min(lo, v), hi = std::max(hi, v);
        if (!std::isfinite(lo))
            return {0.0, 1.0};
        if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi)))
            return {lo - std::max(0.5, 0.1 * std::fabs(lo)), hi + std::max(0.5, 0.1 * std::fabs(hi))};
        const double pad = 0.06 * (hi - lo);
        return {lo - pad, hi + pad};
    }

    void drawPlotFrame(cairo_t *cr, const PlotAxis &axis, const std::string &title, const std::string &yLabel,
                       const std::string &xLabel)
    {
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
        cairo_set_font_size(cr, 16);
        cairo_set_source_rgb(cr, 0, 0, 0);
        centredText(cr, kPlotWidth / 2, 30, title);
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, 12);
        const double step = tickStep(axis.hi - axis.lo);
        cairo_set_line_width(cr, 1);
        for (double v = std::ceil(axis.lo / step) * step; v <= axis.hi + 1e-9 * step; v += step)
        {
            cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
            cairo_move_to(cr, kPlotLeft, std::round(axis.y(v)) + 0.5);
            cairo_line_to(cr, kPlotWidth - kPlotRight, std::round(axis.y(v)) + 0.5);
            cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            const std::string label = tickLabel(v, step);
            cairo_text_extents_t e;
            cairo_text_extents(cr, label.c_str(), &e);
            cairo_move_to(cr, kPlotLeft - 8 - e.width - e.x_bearing, axis.y(v) + 4);
            cairo_show_text(cr, label.c_str());
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_rectangle(cr, kPlotLeft + 0.5, kPlotTop + 0.5, kPlotWidth - kPlotLeft - kPlotRight - 1,
                        kPlotHeight - kPlotTop - kPlotBottom - 1);
        cairo_stroke(cr);
        cairo_save(cr);
        cairo_translate(cr, 20, (kPlotTop + kPlotHeight - kPlotBottom) / 2);
        cairo_rotate(cr, -M_PI / 2);
        centredText(cr, 0, 0, yLabel);
        cairo_restore(cr);
        centredText(cr, (kPlotLeft + kPlotWidth - kPlotRight) / 2, kPlotHeight - 16, xLabel);
    }

    double tickStep(double range)
    {
        const double raw = range / 5.0;
        const double power = std::pow(10.0, std::floor(std::log10(raw)));
        for (double m : {1.0, 2.0, 5.0})
            if (m * power >= raw)
                return m * power;
        return 10.0 * power;
    }

    std::string tickLabel(double v, double step)
    {
        const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
        std::ostringstream s;
        s << std::fixed << std::setprecision(decimals) << (std::fabs(v) < step * 1e-9 ? 0.0 : v);
        return s.str();
    }

    void centredText(cairo_t *cr, double x, double y, const std::string &text)
    {
        cairo_text_extents_t e;
        cairo_text_extents(cr, text.c_str(), &e);
        cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
        cairo_show_text(cr, text.c_str());
    }

    std::string plotFileKey(const std::string &key)
    {
        std::string out = key;
        for (char &c : out)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
                c = '_';
        return out;
    }

    void createPlotDirectory(const std::string &directory)
    {
        std::error_code ec;
        std::filesystem::create_directories(directory, ec);
        if (ec)
            throw InputError(directory, "cannot create the plot directory: " + ec.message());
    }

    void writePlotPng(cairo_surface_t *surface, const std::string &path)
    {
        const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
        cairo_surface_destroy(surface);
        if (status != CAIRO_STATUS_SUCCESS)
            throw InputError(path, std::string("cannot write the PNG: ") + cairo_status_to_string(status));
    }
}  // namespace fleet
