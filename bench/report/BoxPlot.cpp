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
        constexpr double width = 760, height = 480;
        constexpr double left = 86, right = 24, top = 56, bottom = 64;

        double quantile(const std::vector<double> &sorted, double p)
        {
            const double rank = p * static_cast<double>(sorted.size() - 1);
            const auto below = static_cast<std::size_t>(std::floor(rank));
            const std::size_t above = std::min(below + 1, sorted.size() - 1);
            return sorted[below] + (rank - static_cast<double>(below)) * (sorted[above] - sorted[below]);
        }

        struct Axis
        {
            double lo, hi;
            double y(double v) const
            {
                return top + (height - top - bottom) * (hi - v) / (hi - lo);
            }
        };

        Axis valueAxis(const std::vector<std::vector<double>> &samples)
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

        void drawFrame(cairo_t *cr, const Axis &axis, const std::string &title, const std::string &yLabel)
        {
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_paint(cr);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            cairo_set_font_size(cr, 16);
            cairo_set_source_rgb(cr, 0, 0, 0);
            centredText(cr, width / 2, 30, title);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, 12);
            const double step = tickStep(axis.hi - axis.lo);
            cairo_set_line_width(cr, 1);
            for (double v = std::ceil(axis.lo / step) * step; v <= axis.hi + 1e-9 * step; v += step)
            {
                cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
                cairo_move_to(cr, left, std::round(axis.y(v)) + 0.5);
                cairo_line_to(cr, width - right, std::round(axis.y(v)) + 0.5);
                cairo_stroke(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                const std::string label = tickLabel(v, step);
                cairo_text_extents_t e;
                cairo_text_extents(cr, label.c_str(), &e);
                cairo_move_to(cr, left - 8 - e.width - e.x_bearing, axis.y(v) + 4);
                cairo_show_text(cr, label.c_str());
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_rectangle(cr, left + 0.5, top + 0.5, width - left - right - 1, height - top - bottom - 1);
            cairo_stroke(cr);
            cairo_save(cr);
            cairo_translate(cr, 20, (top + height - bottom) / 2);
            cairo_rotate(cr, -M_PI / 2);
            centredText(cr, 0, 0, yLabel);
            cairo_restore(cr);
            centredText(cr, (left + width - right) / 2, height - 16, "policy");
        }

        void drawBox(cairo_t *cr, const Axis &axis, double x, double half, const BoxStats &b, int colour)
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

        std::string fileKey(const std::string &key)
        {
            std::string out = key;
            for (char &c : out)
                if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
                    c = '_';
            return out;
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
        cairo_surface_t *surface =
            cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width), static_cast<int>(height));
        cairo_t *cr = cairo_create(surface);
        const Axis axis = valueAxis(samples);
        drawFrame(cr, axis, title, yLabel);
        const double slot = (width - left - right) / std::max<std::size_t>(1, policies.size());
        for (std::size_t p = 0; p < policies.size(); ++p)
        {
            const double x = left + slot * (static_cast<double>(p) + 0.5);
            const BoxStats b = boxStats(p < samples.size() ? samples[p] : std::vector<double>{});
            cairo_set_font_size(cr, 12);
            cairo_set_source_rgb(cr, 0, 0, 0);
            centredText(cr, x, height - bottom + 18, policies[p] + " (n=" + std::to_string(b.n) + ")");
            if (b.n == 0)
                centredText(cr, x, (top + height - bottom) / 2, "no completed runs");
            else
                drawBox(cr, axis, x, std::min(40.0, slot * 0.3), b, static_cast<int>(p));
        }
        cairo_destroy(cr);
        const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
        cairo_surface_destroy(surface);
        if (status != CAIRO_STATUS_SUCCESS)
            throw InputError(path, std::string("cannot write the PNG: ") + cairo_status_to_string(status));
    }

    std::vector<std::string> writeBoxPlots(const std::string &directory, const std::vector<std::string> &policies,
                                           const std::vector<MetricSamples> &rows, const std::string &subtitle)
    {
        std::error_code ec;
        std::filesystem::create_directories(directory, ec);
        if (ec)
            throw InputError(directory, "cannot create the plot directory: " + ec.message());
        std::vector<std::string> paths;
        for (const MetricSamples &row : rows)
        {
            const std::string path = (std::filesystem::path(directory) / (fileKey(row.key) + ".png")).string();
            const std::string title = subtitle.empty() ? row.label : row.label + " - " + subtitle;
            drawBoxPlot(path, title, row.unit.empty() ? row.label : row.label + " (" + row.unit + ")", policies,
                        row.perPolicy);
            paths.push_back(path);
        }
        return paths;
    }
}  // namespace fleet
