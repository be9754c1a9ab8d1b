#include "bench/report/Figure.h"

#include <cairo.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace fleet
{
    void robotColour(int i, double &r, double &g, double &b)
    {
        static const double palette[][3] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                            {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                            {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                                            {0.09, 0.75, 0.81}};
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

        void drawTasks(cairo_t *cr, const World &world, const EpisodeResult &result, double maxUtility)
        {
            for (std::size_t k = 0; k < world.tasks.size(); ++k)
            {
                const Task &t = world.tasks[k];
                const Vec2 c = cellCentre(t.cell);
                const double radius = 0.25 + 0.6 * std::sqrt(t.utility / maxUtility);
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
                cairo_set_line_width(cr, 0.06);
                cairo_stroke(cr);
                cairo_set_font_size(cr, 0.7);
                cairo_move_to(cr, c.x + radius + 0.05, c.y - radius);
                cairo_show_text(cr, ("T" + std::to_string(t.id)).c_str());
                cairo_new_path(cr);
            }
        }

        void drawPlans(cairo_t *cr, const EpisodeResult &result)
        {
            const double dash[] = {0.3, 0.2};
            cairo_set_dash(cr, dash, 2, 0);
            cairo_set_line_width(cr, 0.10);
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

        void drawTrajectories(cairo_t *cr, const World &world, const EpisodeResult &result)
        {
            cairo_set_line_width(cr, 0.14);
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
                cairo_move_to(cr, 0.55, 0);
                cairo_line_to(cr, -0.35, 0.35);
                cairo_line_to(cr, -0.35, -0.35);
                cairo_close_path(cr);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                cairo_set_line_width(cr, 0.05);
                cairo_stroke(cr);
                cairo_restore(cr);
                cairo_set_line_width(cr, 0.14);
            }
        }

        void drawBeliefs(cairo_t *cr, const EpisodeResult &result)
        {
            for (std::size_t i = 0; i < result.finalBeliefs.size(); ++i)
            {
                double r, g, b;
                robotColour(static_cast<int>(i), r, g, b);
                const Belief &bel = result.finalBeliefs[i];
                if (i < result.finalScans.size())
                {
                    cairo_set_source_rgba(cr, 0.9, 0.1, 0.1, 0.35);
                    cairo_set_line_width(cr, 0.03);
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
                const double a = std::max(0.08, std::sqrt(5.991 * ev(1))), c = std::max(0.08, std::sqrt(5.991 * ev(0)));
                const double angle = std::atan2(eig.eigenvectors()(1, 1), eig.eigenvectors()(0, 1));
                cairo_save(cr);
                cairo_translate(cr, bel.mean.x(), bel.mean.y());
                cairo_rotate(cr, angle);
                cairo_scale(cr, a, c);
                cairo_arc(cr, 0, 0, 1, 0, 2 * M_PI);
                cairo_restore(cr);
                cairo_set_source_rgb(cr, r * 0.6, g * 0.6, b * 0.6);
                cairo_set_line_width(cr, 0.06);
                cairo_stroke(cr);
            }
        }

        void legendEntry(cairo_t *cr, int &y, const char *text, double r, double g, double b, int kind)
        {
            cairo_set_source_rgb(cr, r, g, b);
            if (kind == 0)
            {
                cairo_rectangle(cr, 12, y - 10, 16, 12);
                cairo_fill(cr);
            }
            else if (kind == 1)
            {
                cairo_arc(cr, 20, y - 4, 6, 0, 2 * M_PI);
                cairo_fill(cr);
            }
            else
            {
                const double dash[] = {5, 3};
                cairo_set_dash(cr, dash, kind == 2 ? 2 : 0, 0);
                cairo_set_line_width(cr, 2.5);
                cairo_move_to(cr, 8, y - 4);
                cairo_line_to(cr, 32, y - 4);
                cairo_stroke(cr);
                cairo_set_dash(cr, nullptr, 0, 0);
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_move_to(cr, 40, y);
            cairo_show_text(cr, text);
            y += 20;
        }

        void drawLegend(cairo_t *cr, int x0, const std::string &title, const World &world)
        {
            cairo_save(cr);
            cairo_translate(cr, x0, 0);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            cairo_set_font_size(cr, 13);
            cairo_set_source_rgb(cr, 0, 0, 0);
            int y = 22;
            for (std::size_t start = 0; start < title.size();)  // one line per " - " part
            {
                const std::size_t end = std::min(title.find(" - ", start), title.size());
                cairo_move_to(cr, 10, y);
                cairo_show_text(cr, title.substr(start, end - start).c_str());
                y += 17;
                start = end + 3;
            }
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, 12);
            y += 10;
            legendEntry(cr, y, "obstacle", 0.25, 0.25, 0.28, 0);
            legendEntry(cr, y, "inflation margin (G~)", 0.98, 0.80, 0.60, 0);
            if (world.spawnZone)
                legendEntry(cr, y, "spawn zone", 0.86, 0.92, 0.99, 0);
            legendEntry(cr, y, "task done (size: utility)", 0.10, 0.70, 0.20, 1);
            legendEntry(cr, y, "task failed / expired", 0.85, 0.10, 0.10, 1);
            legendEntry(cr, y, "task open", 0.55, 0.55, 0.55, 1);
            legendEntry(cr, y, "planned path", 0.3, 0.3, 0.3, 2);
            legendEntry(cr, y, "executed trajectory", 0.3, 0.3, 0.3, 3);
            legendEntry(cr, y, "LiDAR rays (final)", 0.9, 0.4, 0.4, 3);
            y += 6;
            for (int i = 0; i < std::min(world.robotCount(), 10); ++i)
            {
                double r, g, b;
                robotColour(i, r, g, b);
                const std::string label = "robot " + std::to_string(i);
                legendEntry(cr, y, label.c_str(), r, g, b, 3);
            }
            cairo_restore(cr);
        }
    }  // namespace

    void drawEpisodeFigure(const std::string &path, const World &world, const EpisodeResult &result,
                           const std::string &title, const FigureOverlay &overlay)
    {
        const int W = world.grid.width(), H = world.grid.height();
        const double scale = std::clamp(1400.0 / std::max(W, H), 4.0, 28.0);
        const int pw = static_cast<int>(W * scale) + kLegendWidth, ph = std::max(static_cast<int>(H * scale), 420);
        cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, pw, ph);
        cairo_t *cr = cairo_create(surface);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        cairo_save(cr);
        cairo_scale(cr, scale, scale);
        cairo_rectangle(cr, 0, 0, W, H);  // nothing (rays at max range) spills into the legend
        cairo_clip(cr);
        drawCells(cr, world);
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);  // grid lines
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
        if (overlay)
            overlay(cr);
        double maxU = 1e-9;
        for (const Task &t : world.tasks)
            maxU = std::max(maxU, t.utility);
        drawPlans(cr, result);
        drawTasks(cr, world, result, maxU);
        drawTrajectories(cr, world, result);
        drawBeliefs(cr, result);
        cairo_restore(cr);
        drawLegend(cr, static_cast<int>(W * scale), title, world);
        const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
        if (status != CAIRO_STATUS_SUCCESS)
            throw InputError(path, std::string("cannot write PNG: ") + cairo_status_to_string(status));
    }
}  // namespace fleet
