#include "bench/report/EpisodeReport.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/MetricTable.h"

namespace fleet
{
    nlohmann::ordered_json metricsJson(const EpisodeMetrics &m, bool timing)
    {
        nlohmann::ordered_json j;
        for (const MetricDefinition &d : metricTable())
        {
            if (!d.reproducible && !timing)
                continue;
            if (d.type == MetricType::Integer)
                j[d.key] = m.*d.integer;
            else if (std::isfinite(m.*d.real))
                j[d.key] = m.*d.real;
            else
                j[d.key] = nullptr;  // e.g. mean_nees without a covariance to normalise by (estimation off)
        }
        return j;
    }

    nlohmann::ordered_json episodeJson(const World &world, const std::string &policy, const EpisodeResult &result,
                                       bool timing)
    {
        const Scenario &sc = world.scenario;
        nlohmann::ordered_json j;
        j["policy"] = policy;
        j["seed"] = world.seed;
        j["scenario"] = sc.name;
        j["scenario_source"] = sc.source;
        j["map"] = sc.map.file.empty() ? std::string("generated warehouse") : sc.map.file;
        j["map_size"] = {world.grid.width(), world.grid.height()};
        if (sc.units.metres)  // the scenario's metres as converted to cells ("radius 0.2 m = 4 cells", ...)
        {
            j["metres_per_cell"] = sc.units.metresPerCell;
            j["unit_conversions"] = sc.units.conversions;
        }
        j["robots"] = world.robotCount();
        j["tasks"] = world.tasks.size();
        j["dt"] = sc.dt;
        j["max_steps"] = sc.maxSteps;
        j["metrics"] = metricsJson(result.metrics, timing);
        nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
        for (std::size_t k = 0; k < world.tasks.size(); ++k)
        {
            const Task &t = world.tasks[k];
            tasks.push_back({{"id", t.id},
                             {"location", {t.cell.x, t.cell.y}},
                             {"release", t.release},
                             {"deadline", t.deadline},
                             {"duration", t.duration},
                             {"utility", t.utility},
                             {"success", t.success},
                             {"status", toString(result.taskStatus[k])},
                             {"robot", result.servedBy[k]}});
        }
        j["task_outcomes"] = tasks;
        nlohmann::ordered_json events = nlohmann::ordered_json::array();
        for (const ReplanEvent &e : result.replanEvents)
        {
            nlohmann::ordered_json event = {{"step", e.step},
                                            {"time", e.step * sc.dt},
                                            {"reason", toString(e.reason)},
                                            {"planner", e.planner},
                                            {"fallback", e.fallback}};
            if (timing)
                event["planning_time"] = e.planningSeconds;
            events.push_back(event);
        }
        j["replan_events"] = events;
        return j;
    }

    void printMetricsTable(std::ostream &out, const World &world, const std::string &policy,
                           const EpisodeResult &result, bool timing)
    {
        const EpisodeMetrics &m = result.metrics;
        const Scenario &sc = world.scenario;
        out << "fleet run: policy " << policy << ", scenario " << sc.name << ", seed " << world.seed << "\n"
            << "  map " << world.grid.width() << " x " << world.grid.height() << ", " << world.robotCount()
            << " robots, " << world.tasks.size() << " tasks, dt " << sc.dt << " s, max " << sc.maxSteps << " steps\n\n";
        auto row = [&](const std::string &name, const std::string &value)
        { out << "  " << std::left << std::setw(34) << name << value << '\n'; };
        auto num = [](double v, int prec)
        {
            std::ostringstream s;
            s << std::fixed << std::setprecision(prec) << v;
            return s.str();
        };
        for (const MetricDefinition &d : metricTable())
        {
            if (!d.reproducible && !timing)
                continue;
            std::string value = !d.present(m)                   ? d.absentText
                                : d.type == MetricType::Integer ? std::to_string(m.*d.integer)
                                                                : num(m.*d.real, d.runDecimals);
            if (d.outOfTaskCount)
                value += " / " + std::to_string(world.tasks.size());
            row(d.runLabel, value);
        }
    }
}  // namespace fleet
