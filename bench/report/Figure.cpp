#include "bench/report/Figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/Error.h"

namespace fleet
{
    void robotColour(int i, double &r, double &g, double &b)
    {
        static const double palette[][3] = {
            {0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74},
            {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};
        const auto &c = palette[static_cast<std::size_t>(i) % 10];
        r = c[0];
        g = c[1];
        b = c[2];
    }

    namespace
    {
        constexpr int kLegendWidth = 260;

        void drawCells(cairo_t *cr, const World &world)
        {
            for (int y = 0; y < world.grid.height(); ++y)
                for (int x = 0; x < world.grid.width(); ++x)
                {
                    if (world.grid.blocked(x, y))
                        cairo_set_source_rgb(cr, 0.25, 0.25, 0.28);
                    else if (world.planning.blocked(x, y))
                        cairo_set_source_rgb(cr, 0.98, 0.80, 0.60);  // inflation margin
                    else if (world.spawnZone && world.spawnZone->contains({x, y}))
                        cairo_set_source_rgb(cr, 0.86, 0.92, 0.99);
                    else
                        continue;
                    cairo_rectangle(cr, x, y, 1, 1);
                    cairo_fill(cr);
                }
        }

        void drawTasks(cairo_t *cr, const World &world, const EpisodeResult &result, double maxUtility, double px)
        {
            const bool labels = world.tasks.size() <= 60 && px < 0.1;  // ids only where they can be read
            for (std::size_t k = 0; k < world.tasks.size(); ++k)
            {
                const Task &t = world.tasks[k];
                const Vec2 c = cellCentre(t.cell);
                const double radius = std::max(0.25 + 0.6 * std::sqrt(t.utility / maxUtility), 3.5 * px);
                const TaskStatus s = k < result.taskStatus.size() ? result.taskStatus[k] : TaskStatus::Open;
                if (s == TaskStatus::Succeeded)
                    cairo_set_source_rgba(cr, 0.10, 0.70, 0.20, 0.85);
                else if (s == TaskStatus::Failed || s == TaskStatus::Expired)
                    cairo_set_source_rgba(cr, 0.85, 0.10, 0.10, 0.85);
                else
                    cairo_set_source_rgba(cr, 0.55, 0.55, 0.55, 0.85);
                cairo_new_path(cr);  // drop the current point the label left, or the arc starts with a line
                cairo_arc(cr, c.x, c.y, radius, 0, 2 * M_PI);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                cairo_set_line_width(cr, std::max(0.06, px));
                cairo_stroke(cr);
                if (!labels)
                    continue;
                cairo_set_font_size(cr, std::max(0.7, 11 * px));
                cairo_move_to(cr, c.x + radius + 0.05, c.y - radius);
                cairo_show_text(cr, ("T" + std::to_string(t.id)).c_str());
                cairo_new_path(cr);
            }
        }

        void drawPlans(cairo_t *cr, const EpisodeResult &result, double px)
        {
            const double dash[] = {std::max(0.3, 5 * px), std::max(0.2, 3 * px)};
            cairo_set_dash(cr, dash, 2, 0);
            cairo_set_line_width(cr, std::max(0.10, 1.2 * px));
            for (std::size_t i = 0; i < result.plans.size(); ++i)
            {
                double r, g, b;
                robotColour(static_cast<int>(i), r, g, b);
                cairo_set_source_rgba(cr, r, g, b, 0.55);
                for (const RobotPlan &p : result.plans[i])
                {
                    for (std::size_t k = 0; k < p.waypoints.size(); ++k)
                        (k ? cairo_line_to : cairo_move_to)(cr, p.waypoints[k].x, p.waypoints[k].y);
                    cairo_stroke(cr);
                }
            }
            cairo_set_dash(cr, nullptr, 0, 0);
        }

        void drawTrajectories(cairo_t *cr, const World &world, const EpisodeResult &result, double px)
        {
            const double width = std::max(0.14, 1.5 * px), marker = std::max(1.0, 8 * px);
            cairo_set_line_width(cr, width);
            for (std::size_t i = 0; i < result.trajectories.size(); ++i)
            {
                double r, g, b;
                robotColour(static_cast<int>(i), r, g, b);
                cairo_set_source_rgb(cr, r, g, b);
                const Pose &s = world.starts[i];
                cairo_move_to(cr, s.x, s.y);
                for (const Pose &p : result.trajectories[i])
                    cairo_line_to(cr, p.x, p.y);
                cairo_stroke(cr);
                // Start: a triangle pointing along the initial heading.
                cairo_save(cr);
                cairo_translate(cr, s.x, s.y);
                cairo_rotate(cr, s.theta);
                cairo_scale(cr, marker, marker);
                cairo_move_to(cr, 0.55, 0);
                cairo_line_to(cr, -0.35, 0.35);
                cairo_line_to(cr, -0.35, -0.35);
                cairo_close_path(cr);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                cairo_set_line_width(cr, 0.05);
                cairo_stroke(cr);
                cairo_restore(cr);
                cairo_set_line_width(cr, width);
            }
        }

        void drawBeliefs(cairo_t *cr, const EpisodeResult &result, double px)
        {
            for (std::size_t i = 0; i < result.finalBeliefs.size(); ++i)
            {
                double r, g, b;
                robotColour(static_cast<int>(i), r, g, b);
                const Belief &bel = result.finalBeliefs[i];
                if (i < result.finalScans.size())
                {
                    cairo_set_source_rgba(cr, 0.9, 0.1, 0.1, 0.35);
                    cairo_set_line_width(cr, std::max(0.03, 0.6 * px));
                    for (const Vec2 &e : result.finalScans[i])
                    {
                        cairo_move_to(cr, bel.mean.x(), bel.mean.y());
                        cairo_line_to(cr, e.x, e.y);
                    }
                    cairo_stroke(cr);
                }
                // 95% ellipse of the position covariance (chi-square 2 dof: 5.991), drawn at least visible.
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(bel.covariance.topLeftCorner<2, 2>());
                const auto ev = eig.eigenvalues();
                if (!(ev.minCoeff() >= 0) || ev.maxCoeff() <= 0)
                    continue;
                const double a = std::max(std::max(0.08, 2 * px), std::sqrt(5.991 * ev(1)));
                const double c = std::max(std::max(0.08, 2 * px), std::sqrt(5.991 * ev(0)));
                const double angle = std::atan2(eig.eigenvectors()(1, 1), eig.eigenvectors()(0, 1));
                cairo_save(cr);
                cairo_translate(cr, bel.mean.x(), bel.mean.y());
                cairo_rotate(cr, angle);
                cairo_scale(cr, a, c);
                cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
                cairo_restore(cr);
                cairo_set_source_rgb(cr, r * 0.6, g * 0.6, b * 0.6);
                cairo_set_line_width(cr, std::max(0.06, px));
                cairo_stroke(cr);
            }
        }

        void legendEntry(cairo_t *cr, double &y, const FigureLegendEntry &e)
        {
            cairo_set_source_rgba(cr, e.r, e.g, e.b, e.a);
            switch (e.kind)
            {
                case FigureLegendEntry::Box:
                    cairo_rectangle(cr, 12, y - 10, 16, 12);
                    cairo_fill(cr);
                    break;
                case FigureLegendEntry::Disc:
                    cairo_arc(cr, 20, y - 4, 6, 0, 2 * M_PI);
                    cairo_fill(cr);
                    break;
                default:
                {
                    const double dash[] = {5, 3};
                    cairo_set_dash(cr, dash, e.kind == FigureLegendEntry::Dashed ? 2 : 0, 0);
                    cairo_set_line_width(cr, e.kind == FigureLegendEntry::Band ? 9 : 2.5);
                    cairo_move_to(cr, 8, y - 4);
                    cairo_line_to(cr, 32, y - 4);
                    cairo_stroke(cr);
                    cairo_set_dash(cr, nullptr, 0, 0);
                }
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_move_to(cr, 40, y);
            cairo_show_text(cr, e.label.c_str());
            y += 19;
        }

        /** The legend rows of the layers drawEpisodeFigure draws itself. */
        std::vector<FigureLegendEntry> baseLegend(const World &world)
        {
            using E = FigureLegendEntry;
            std::vector<E> rows = {{"obstacle", 0.25, 0.25, 0.28, 1, E::Box},
                                   {"inflation margin (free in G, blocked in G~)", 0.98, 0.80, 0.60, 1, E::Box}};
            if (world.spawnZone)
                rows.push_back({"spawn zone", 0.86, 0.92, 0.99, 1, E::Box});
            rows.push_back({"task succeeded (area: utility)", 0.10, 0.70, 0.20, 1, E::Disc});
            rows.push_back({"task failed / expired", 0.85, 0.10, 0.10, 1, E::Disc});
            rows.push_back({"task still open", 0.55, 0.55, 0.55, 1, E::Disc});
            rows.push_back({"planned paths (robot colour)", 0.3, 0.3, 0.3, 1, E::Dashed});
            rows.push_back({"executed trajectory (robot colour)", 0.3, 0.3, 0.3, 1, E::Line});
            rows.push_back({"start pose (triangle along heading)", 0.3, 0.3, 0.3, 1, E::Disc});
            rows.push_back({"final belief: 95 % position ellipse", 0.2, 0.2, 0.45, 1, E::Line});
            rows.push_back({"final LiDAR rays", 0.9, 0.4, 0.4, 1, E::Line});
            return rows;
        }

        double legendHeight(std::size_t titleLines, std::size_t rows, int robots)
        {
            return 22 + 17.0 * titleLines + 10 + 19.0 * rows + 6 + 19.0 * (robots <= 12 ? robots : 2) + 10;
        }

        std::vector<std::string> titleLines(const std::string &title)
        {
            std::vector<std::string> lines;  // one line per " - " part
            for (std::size_t start = 0; start < title.size();)
            {
                const std::size_t end = std::min(title.find(" - ", start), title.size());
                lines.push_back(title.substr(start, end - start));
                start = end + 3;
            }
            return lines;
        }

        void drawLegend(cairo_t *cr, double x0, const std::vector<std::string> &title,
                        const std::vector<FigureLegendEntry> &rows, int robots)
        {
            cairo_save(cr);
            cairo_translate(cr, x0, 0);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            cairo_set_font_size(cr, 13);
            cairo_set_source_rgb(cr, 0, 0, 0);
            double y = 22;
            for (const std::string &line : title)
            {
                cairo_move_to(cr, 10, y);
                cairo_show_text(cr, line.c_str());
                y += 17;
            }
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, 12);
            y += 10;
            for (const FigureLegendEntry &e : rows)
                legendEntry(cr, y, e);
            y += 6;
            if (robots <= 12)
                for (int i = 0; i < robots; ++i)
                {
                    FigureLegendEntry e{"robot " + std::to_string(i), 0, 0, 0, 1, FigureLegendEntry::Line};
                    robotColour(i, e.r, e.g, e.b);
                    legendEntry(cr, y, e);
                }
            else
            {
                // Many robots: one swatch strip of the cycled palette instead of a row per robot.
                for (int k = 0; k < 10; ++k)
                {
                    double r, g, b;
                    robotColour(k, r, g, b);
                    cairo_set_source_rgb(cr, r, g, b);
                    cairo_rectangle(cr, 12 + 16 * k, y - 10, 14, 12);
                    cairo_fill(cr);
                }
                y += 19;
                cairo_set_source_rgb(cr, 0, 0, 0);
                cairo_move_to(cr, 12, y);
                cairo_show_text(cr, (std::to_string(robots) + " robots, colour = id mod 10").c_str());
            }
            cairo_restore(cr);
        }

        /** A tick spacing in cells that puts ticks at least 40 pixels apart. */
        int tickStep(double scale)
        {
            for (int step : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000})
                if (step * scale >= 40)
                    return step;
            return 2000;
        }

        void drawAxes(cairo_t *cr, double left, double top, int W, int H, double scale, const std::string &time)
        {
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, 11);
            cairo_set_line_width(cr, 1);
            const int step = tickStep(scale);
            cairo_text_extents_t ext;
            for (int x = 0; x <= W; x += step)
            {
                const double p = left + x * scale;
                cairo_move_to(cr, p, top + H * scale);
                cairo_line_to(cr, p, top + H * scale + 5);
                cairo_stroke(cr);
                const std::string label = std::to_string(x);
                cairo_text_extents(cr, label.c_str(), &ext);
                cairo_move_to(cr, p - ext.width / 2, top + H * scale + 17);
                cairo_show_text(cr, label.c_str());
            }
            for (int y = 0; y <= H; y += step)
            {
                const double p = top + y * scale;
                cairo_move_to(cr, left - 5, p);
                cairo_line_to(cr, left, p);
                cairo_stroke(cr);
                const std::string label = std::to_string(y);
                cairo_text_extents(cr, label.c_str(), &ext);
                cairo_move_to(cr, left - 8 - ext.width, p + 4);
                cairo_show_text(cr, label.c_str());
            }
            // axis names, the scale bar and the simulated time under the map
            const double base = top + H * scale + 34;
            cairo_move_to(cr, left, base);
            cairo_show_text(cr, "x, y in cells (y down, MovingAI convention)");
            const double barX = left + 260, bar = step * scale;
            cairo_set_line_width(cr, 2);
            cairo_move_to(cr, barX, base - 4);
            cairo_line_to(cr, barX + bar, base - 4);
            cairo_move_to(cr, barX, base - 9);
            cairo_line_to(cr, barX, base + 1);
            cairo_move_to(cr, barX + bar, base - 9);
            cairo_line_to(cr, barX + bar, base + 1);
            cairo_stroke(cr);
            cairo_move_to(cr, barX + bar + 6, base);
            cairo_show_text(cr, (std::to_string(step) + (step == 1 ? " cell" : " cells")).c_str());
            cairo_move_to(cr, barX + bar + 70, base);
            cairo_show_text(cr, time.c_str());
        }

        std::string lowerExtension(const std::string &path)
        {
            std::string ext = std::filesystem::path(path).extension().string();
            for (char &c : ext)
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            return ext;
        }
    }  // namespace

    void checkFigurePath(const std::string &path)
    {
        const std::string ext = lowerExtension(path);
        if (ext != ".png" && ext != ".svg" && ext != ".pdf")
            throw InputError(path,
                             "a figure is written as .png, .svg or .pdf (by the file's extension), not '" + ext + "'");
    }

    namespace
    {
        void drawEpisode(cairo_t *cr, const World &world, const EpisodeResult &result, const FigureOverlay &overlay,
                         const std::vector<std::string> &lines, const std::vector<FigureLegendEntry> &rows, int W,
                         int H, double scale)
        {
            constexpr double left = 44, top = 10;
            const double px = 1.0 / scale;
            const double legendX = left + W * scale + 10;
            cairo_save(cr);
            cairo_translate(cr, left, top);
            cairo_scale(cr, scale, scale);
            cairo_rectangle(cr, 0, 0, W, H);  // nothing (rays at max range) spills into the legend
            cairo_clip(cr);
            drawCells(cr, world);
            if (scale >= 8)  // grid lines only where cells are large enough to tell apart
            {
                cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
                cairo_set_line_width(cr, 0.02);
                for (int x = 0; x <= W; ++x)
                {
                    cairo_move_to(cr, x, 0);
                    cairo_line_to(cr, x, H);
                }
                for (int y = 0; y <= H; ++y)
                {
                    cairo_move_to(cr, 0, y);
                    cairo_line_to(cr, W, y);
                }
                cairo_stroke(cr);
            }
            if (overlay.draw)
                overlay.draw(cr, px);
            double maxU = 1e-9;
            for (const Task &t : world.tasks)
                maxU = std::max(maxU, t.utility);
            drawPlans(cr, result, px);
            drawTasks(cr, world, result, maxU, px);
            drawTrajectories(cr, world, result, px);
            drawBeliefs(cr, result, px);
            cairo_restore(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 1);
            cairo_rectangle(cr, left, top, W * scale, H * scale);
            cairo_stroke(cr);
            std::ostringstream time;
            time << "t = 0 to " << result.metrics.steps * world.scenario.dt << " s (" << result.metrics.steps
                 << " steps of " << world.scenario.dt << " s)";
            drawAxes(cr, left, top, W, H, scale, time.str());
            drawLegend(cr, legendX, lines, rows, world.robotCount());
        }
    }  // namespace

    void drawEpisodeFigure(const std::string &path, const World &world, const EpisodeResult &result,
                           const std::string &title, const FigureOverlay &overlay)
    {
        checkFigurePath(path);
        const int W = world.grid.width(), H = world.grid.height();
        const double scale = std::clamp(1400.0 / std::max(W, H), 4.0, 28.0);
        constexpr double left = 44, top = 10, bottom = 46;
        std::vector<FigureLegendEntry> rows = baseLegend(world);
        rows.insert(rows.end(), overlay.legend.begin(), overlay.legend.end());
        const std::vector<std::string> lines = titleLines(title);
        const double legendX = left + W * scale + 10;
        const int pw = static_cast<int>(std::ceil(legendX + kLegendWidth + 40));
        const int ph = static_cast<int>(
            std::ceil(std::max(top + H * scale + bottom, legendHeight(lines.size(), rows.size(), world.robotCount()))));
        renderFigure(path, pw, ph,
                     [&](cairo_t *cr) { drawEpisode(cr, world, result, overlay, lines, rows, W, H, scale); });
    }

    void renderFigure(const std::string &path, int width, int height, const std::function<void(cairo_t *)> &draw)
    {
        checkFigurePath(path);
        const std::string ext = lowerExtension(path);
        cairo_surface_t *surface = ext == ".svg"   ? cairo_svg_surface_create(path.c_str(), width, height)
                                   : ext == ".pdf" ? cairo_pdf_surface_create(path.c_str(), width, height)
                                                   : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
        cairo_t *cr = cairo_create(surface);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        draw(cr);
        cairo_status_t status = CAIRO_STATUS_SUCCESS;
        if (ext == ".png")
            status = cairo_surface_write_to_png(surface, path.c_str());
        cairo_destroy(cr);
        cairo_surface_finish(surface);
        if (status == CAIRO_STATUS_SUCCESS)
            status = cairo_surface_status(surface);
        cairo_surface_destroy(surface);
        if (status != CAIRO_STATUS_SUCCESS)
            throw InputError(path, std::string("cannot write the figure: ") + cairo_status_to_string(status));
    }
}  // namespace fleet
