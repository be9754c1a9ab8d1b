#include "bench/report/MapfSummary.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/report/ContentHash.h"
#include "bench/report/Figure.h"
#include "bench/report/OmplLog.h"
#include "bench/report/PlotAxes.h"
#include "core/Error.h"

namespace fleet
{
    MapfRunRecord mapfRunRecord(const std::string &planner, const std::map<std::string, std::string> &run)
    {
        auto number = [&run](const std::string &key)
        {
            const auto it = run.find(key);
            if (it == run.end() || it->second.empty())
                return std::nan("");
            std::size_t used = 0;
            const double v = std::stod(it->second, &used);
            if (used != it->second.size())
                throw std::invalid_argument(key + ": " + it->second);
            return v;
        };
        MapfRunRecord r;
        // OMPL's benchmark names a geometric planner "geometric_<name>"; the table shows the name.
        const std::string prefix = "geometric_";
        r.planner = planner.rfind(prefix, 0) == 0 ? planner.substr(prefix.size()) : planner;
        const double agents = number("agents INTEGER");
        if (!(agents >= 1 && agents <= 1e9) || agents != std::floor(agents))
            throw std::invalid_argument("agents INTEGER");
        r.agents = static_cast<int>(agents);
        r.solved = number("valid plan BOOLEAN") == 1.0;
        r.time = number("time REAL");
        r.sumOfCosts = r.solved ? number("sum_of_costs INTEGER") : std::nan("");
        r.lowerBound = number("soc_lower_bound INTEGER");
        if (std::isnan(r.time) || std::isnan(r.lowerBound) || (r.solved && std::isnan(r.sumOfCosts)))
            throw std::invalid_argument("a run without time, lower bound or (solved) sum of costs");
        return r;
    }

    MapfLogContents readMapfBenchmarkLogs(const std::vector<std::string> &paths)
    {
        // Properties that may differ between parts of one suite: where the files were, which agent counts a part
        // ran, and whether it finished.
        const std::set<std::string> mayDiffer{"map_file TEXT", "scen_file TEXT", "agent_counts TEXT",
                                              "complete BOOLEAN"};
        MapfLogContents contents;
        std::map<std::string, std::string> firstProperties;
        std::map<std::string, std::string> hashes;  // content hash -> path
        for (const std::string &path : paths)
        {
            const OmplLog log = readOmplLog(path);
            if (!log.properties.count("scen_hash TEXT") || !log.properties.count("agent_counts TEXT"))
                log.fail(log.experimentLine + 1,
                         "not a fleet mapf-bench log (no scen_hash and agent_counts "
                         "experiment properties)");
            const std::string hash = fileContentHash(path, "--from-logs");
            if (!hashes.emplace(hash, path).second)
                log.fail(1, "the same log as " + hashes.at(hash) + " (a log given twice)");
            if (std::find(contents.versions.begin(), contents.versions.end(), log.version) == contents.versions.end())
                contents.versions.push_back(log.version);
            if (log.properties.count("complete BOOLEAN") && log.properties.at("complete BOOLEAN") == "0")
                contents.incomplete.push_back(path);
            if (path == paths.front())
            {
                contents.experiment = log.experiment;
                contents.timeLimit = log.timeLimit;
                contents.mapFile = log.properties.count("map_file TEXT") ? log.properties.at("map_file TEXT") : "";
                firstProperties = log.properties;
            }
            else
            {
                const std::string notPooled = ": logs of different suites are not pooled";
                if (log.experiment != contents.experiment)
                    log.fail(log.experimentLine, "a log of scenario '" + log.experiment + "', not '" +
                                                     contents.experiment + "' as " + paths.front() + notPooled);
                if (log.timeLimit != contents.timeLimit)
                    log.fail(log.experimentLine, "time limit " + log.timeLimit + " s, not " + contents.timeLimit +
                                                     " s as " + paths.front() + notPooled);
                std::set<std::string> keys;
                for (const auto &p : log.properties)
                    keys.insert(p.first);
                for (const auto &p : firstProperties)
                    keys.insert(p.first);
                for (const std::string &key : keys)
                {
                    if (mayDiffer.count(key))
                        continue;
                    const auto here = log.properties.find(key);
                    const auto there = firstProperties.find(key);
                    const std::string mine = here == log.properties.end() ? "absent" : here->second;
                    const std::string theirs = there == firstProperties.end() ? "absent" : there->second;
                    if (mine != theirs)
                        log.fail(here == log.properties.end() ? log.experimentLine + 1 : log.propertyLines.at(key),
                                 "experiment property " + key.substr(0, key.find(' ')) + " = " + mine +
                                     " differs from " + paths.front() + " (" + theirs + ")" + notPooled);
                }
            }
            for (const OmplLogPlanner &planner : log.planners)
                for (std::size_t i = 0; i < planner.runs.size(); ++i)
                {
                    try
                    {
                        contents.runs.push_back(mapfRunRecord(planner.name, planner.runs[i]));
                    }
                    catch (const std::logic_error &e)
                    {
                        log.fail(planner.runLines[i], std::string("bad value in a run line (") + e.what() + ")");
                    }
                }
        }
        return contents;
    }

    std::vector<MapfSummaryRow> summarizeMapfRuns(const std::vector<MapfRunRecord> &runs)
    {
        std::vector<std::string> planners;
        std::map<std::pair<std::string, int>, std::vector<const MapfRunRecord *>> cells;
        for (const MapfRunRecord &r : runs)
        {
            if (std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                planners.push_back(r.planner);
            cells[{r.planner, r.agents}].push_back(&r);
        }
        std::vector<MapfSummaryRow> rows;
        for (const std::string &planner : planners)
            for (const auto &[key, cell] : cells)
            {
                if (key.first != planner)
                    continue;
                MapfSummaryRow row;
                row.planner = planner;
                row.agents = key.second;
                row.runs = static_cast<int>(cell.size());
                double time = 0.0, ratio = 0.0;
                for (const MapfRunRecord *r : cell)
                {
                    time += r->time;
                    if (r->solved)
                    {
                        ++row.solved;
                        ratio += r->lowerBound > 0 ? r->sumOfCosts / r->lowerBound : 1.0;
                    }
                }
                row.successRate = static_cast<double>(row.solved) / row.runs;
                row.meanTime = time / row.runs;
                if (row.solved > 0)
                    row.meanSocRatio = ratio / row.solved;
                rows.push_back(row);
            }
        return rows;
    }

    std::string mapfSummaryTable(const std::string &title, const std::vector<MapfSummaryRow> &rows)
    {
        std::ostringstream out;
        out << title << "\n\n"
            << "| planner | agents | runs | success rate | mean time (s) | SoC / LB |\n"
            << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
        for (const MapfSummaryRow &r : rows)
        {
            out << "| " << r.planner << " | " << r.agents << " | " << r.runs << " | " << std::fixed
                << std::setprecision(2) << r.successRate << " (" << r.solved << '/' << r.runs << ") | "
                << std::setprecision(3) << r.meanTime << " | ";
            if (std::isnan(r.meanSocRatio))
                out << "- |\n";
            else
                out << std::setprecision(3) << r.meanSocRatio << " |\n";
        }
        out << "\nMean time over every run (an unsolved run counts with the time it took, at most the limit); "
               "SoC / LB: mean over the solved runs of the sum of costs over the sum of shortest-path lengths.\n";
        return out.str();
    }

    namespace
    {
        constexpr double kPanelWidth = 380, kPanelHeight = 300, kLeft = 64, kTop = 64, kGap = 76, kBottom = 56;

        struct Range
        {
            double lo, hi;
        };

        Range padded(double lo, double hi, bool fromZero)
        {
            if (!std::isfinite(lo))
                return {0.0, 1.0};
            if (fromZero)
                lo = std::min(lo, 0.0);
            if (hi - lo < 1e-12)
                return {lo - 0.5, hi + 0.5};
            const double pad = 0.06 * (hi - lo);
            return {fromZero ? lo : lo - pad, hi + pad};
        }

        void drawPanel(cairo_t *cr, double x0, const std::string &label, const std::vector<MapfSummaryRow> &rows,
                       const std::vector<std::string> &planners, const std::function<double(const MapfSummaryRow &)> &y,
                       Range yr, Range xr)
        {
            const double y0 = kTop, w = kPanelWidth, h = kPanelHeight;
            auto px = [&](double v) { return x0 + w * (v - xr.lo) / (xr.hi - xr.lo); };
            auto py = [&](double v) { return y0 + h * (yr.hi - v) / (yr.hi - yr.lo); };
            cairo_set_font_size(cr, 12);
            cairo_set_line_width(cr, 1);
            const double ys = tickStep(yr.hi - yr.lo);
            for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys)
            {
                cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
                cairo_move_to(cr, x0, std::round(py(v)) + 0.5);
                cairo_line_to(cr, x0 + w, std::round(py(v)) + 0.5);
                cairo_stroke(cr);
                cairo_set_source_rgb(cr, 0, 0, 0);
                const std::string t = tickLabel(v, ys);
                cairo_text_extents_t e;
                cairo_text_extents(cr, t.c_str(), &e);
                cairo_move_to(cr, x0 - 6 - e.width - e.x_bearing, py(v) + 4);
                cairo_show_text(cr, t.c_str());
            }
            const double xs = std::max(1.0, tickStep(xr.hi - xr.lo));
            for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9; v += xs)
            {
                cairo_set_source_rgb(cr, 0, 0, 0);
                centredText(cr, px(v), y0 + h + 16, tickLabel(v, xs));
            }
            cairo_rectangle(cr, x0 + 0.5, y0 + 0.5, w - 1, h - 1);
            cairo_stroke(cr);
            centredText(cr, x0 + w / 2, y0 + h + 36, "agents");
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
            centredText(cr, x0 + w / 2, y0 - 8, label);
            cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            for (std::size_t p = 0; p < planners.size(); ++p)
            {
                double r, g, b;
                robotColour(static_cast<int>(p), r, g, b);
                cairo_set_source_rgb(cr, r, g, b);
                cairo_set_line_width(cr, 2);
                bool drawing = false;
                for (const MapfSummaryRow &row : rows)
                {
                    if (row.planner != planners[p])
                        continue;
                    const double v = y(row);
                    if (!std::isfinite(v))
                    {
                        drawing = false;  // a gap where the planner solved nothing
                        continue;
                    }
                    if (drawing)
                        cairo_line_to(cr, px(row.agents), py(v));
                    else
                        cairo_move_to(cr, px(row.agents), py(v));
                    drawing = true;
                }
                cairo_stroke(cr);
                for (const MapfSummaryRow &row : rows)
                    if (row.planner == planners[p] && std::isfinite(y(row)))
                    {
                        cairo_new_path(cr);
                        cairo_arc(cr, px(row.agents), py(y(row)), 3.5, 0, 2 * M_PI);
                        cairo_fill(cr);
                    }
            }
        }
    }  // namespace

    void drawMapfSummaryPlot(const std::string &path, const std::string &title, const std::vector<MapfSummaryRow> &rows)
    {
        std::vector<std::string> planners;
        double aLo = INFINITY, aHi = -INFINITY, tHi = -INFINITY, rLo = INFINITY, rHi = -INFINITY;
        for (const MapfSummaryRow &r : rows)
        {
            if (std::find(planners.begin(), planners.end(), r.planner) == planners.end())
                planners.push_back(r.planner);
            aLo = std::min(aLo, static_cast<double>(r.agents));
            aHi = std::max(aHi, static_cast<double>(r.agents));
            tHi = std::max(tHi, r.meanTime);
            if (std::isfinite(r.meanSocRatio))
                rLo = std::min(rLo, r.meanSocRatio), rHi = std::max(rHi, r.meanSocRatio);
        }
        const double span = std::isfinite(aLo) ? aHi - aLo : 0.0;
        const Range xr = !std::isfinite(aLo) ? Range{0, 2}
                         : span < 2          ? Range{aLo - 1, aHi + 1}
                                             : Range{aLo - 0.05 * span, aHi + 0.05 * span};
        const double legendRows = static_cast<double>(planners.size());
        const int width = static_cast<int>(kLeft + 3 * kPanelWidth + 2 * kGap + 24);
        const int height = static_cast<int>(kTop + kPanelHeight + kBottom + 20 * legendRows + 12);
        renderFigure(path, width, height,
                     [&](cairo_t *cr)
                     {
                         cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
                         cairo_set_font_size(cr, 16);
                         cairo_set_source_rgb(cr, 0, 0, 0);
                         centredText(cr, width / 2.0, 26, title);
                         cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
                         double x0 = kLeft;
                         drawPanel(
                             cr, x0, "success rate", rows, planners,
                             [](const MapfSummaryRow &r) { return r.successRate; }, {0.0, 1.05}, xr);
                         x0 += kPanelWidth + kGap;
                         drawPanel(
                             cr, x0, "mean time (s)", rows, planners,
                             [](const MapfSummaryRow &r) { return r.meanTime; }, padded(0.0, tHi, true), xr);
                         x0 += kPanelWidth + kGap;
                         drawPanel(
                             cr, x0, "SoC / lower bound (solved runs)", rows, planners,
                             [](const MapfSummaryRow &r) { return r.meanSocRatio; },
                             std::isfinite(rLo) ? padded(std::min(1.0, rLo), std::max(rHi, 1.0), false) : Range{1, 2},
                             xr);
                         // Legend under the panels: one row per planner.
                         cairo_set_font_size(cr, 13);
                         double y = kTop + kPanelHeight + kBottom;
                         for (std::size_t p = 0; p < planners.size(); ++p, y += 20)
                         {
                             double r, g, b;
                             robotColour(static_cast<int>(p), r, g, b);
                             cairo_set_source_rgb(cr, r, g, b);
                             cairo_set_line_width(cr, 2);
                             cairo_move_to(cr, kLeft, y - 4);
                             cairo_line_to(cr, kLeft + 28, y - 4);
                             cairo_stroke(cr);
                             cairo_arc(cr, kLeft + 14, y - 4, 3.5, 0, 2 * M_PI);
                             cairo_fill(cr);
                             cairo_set_source_rgb(cr, 0, 0, 0);
                             cairo_move_to(cr, kLeft + 36, y);
                             cairo_show_text(cr, planners[p].c_str());
                         }
                     });
    }
}  // namespace fleet
