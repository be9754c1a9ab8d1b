#include "bench/report/MapfReplay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/report/ReplayData.h"

namespace fleet
{
    void writeMapfReplay(const std::string &path, const planners::MapfProblem &problem,
                         const planners::MapfResult &result, const std::string &title)
    {
        const std::size_t n = problem.agentCount();
        long makespan = 0;
        for (const auto &p : result.paths)
            makespan = std::max<long>(makespan, static_cast<long>(p.size()) - 1);
        const double ps = replay::positionScale(problem.grid.width(), problem.grid.height());
        auto cellAt = [&](std::size_t i, long t)
        {
            const auto &p = result.paths[i];
            return p.empty() ? problem.starts[i]
                             : p[static_cast<std::size_t>(std::min<long>(t, static_cast<long>(p.size()) - 1))];
        };
        std::vector<std::int16_t> frames;
        std::vector<double> times;
        std::vector<double> heading(n, 0.0);
        for (long t = 0; t <= makespan; ++t)
        {
            times.push_back(static_cast<double>(t));
            for (std::size_t i = 0; i < n; ++i)
            {
                const Cell c = cellAt(i, t);
                const Cell next = cellAt(i, t + 1);
                if (next != c)
                    heading[i] = std::atan2(next.y - c.y, next.x - c.x);
                const bool arrived = t >= static_cast<long>(result.paths[i].size()) - 1;
                const Vec2 p = cellCentre(c);
                const std::int16_t v[replay::kFields] = {replay::clamp16(p.x * ps),
                                                         replay::clamp16(p.y * ps),
                                                         replay::clamp16(heading[i] * replay::kAngleScale),
                                                         replay::clamp16(p.x * ps),
                                                         replay::clamp16(p.y * ps),
                                                         0,
                                                         0,
                                                         0,
                                                         static_cast<std::int16_t>(arrived ? 0 : (next != c ? 1 : 2)),
                                                         replay::clamp16(static_cast<double>(i))};
                frames.insert(frames.end(), v, v + replay::kFields);
            }
        }
        nlohmann::ordered_json data;
        data["kind"] = "mapf";
        data["title"] = title;
        data["map"] = replay::mapJson(problem.grid, nullptr);
        data["robots"] = n;
        data["radius"] = 0.4;
        data["deltaMin"] = 1.0;
        data["positionScale"] = ps;
        data["angleScale"] = replay::kAngleScale;
        data["axisScale"] = replay::kAxisScale;
        data["fields"] = replay::kFields;
        data["activities"] = {"arrived", "moving", "waiting"};
        data["frameTimes"] = times;
        data["frames"] = replay::base64Int16(frames);
        data["duration"] = static_cast<double>(makespan);
        nlohmann::ordered_json goals = nlohmann::ordered_json::array();
        nlohmann::ordered_json plans = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < n; ++i)
        {
            const long cost = static_cast<long>(result.paths[i].size()) - 1;
            goals.push_back({{"id", i},
                             {"x", problem.goals[i].x},
                             {"y", problem.goals[i].y},
                             {"release", 0},
                             {"deadline", cost},
                             {"duration", 0},
                             {"utility", 1},
                             {"success", 1},
                             {"status", "goal"},
                             {"robot", i},
                             {"serviceStart", cost},
                             {"serviceEnd", cost}});
            std::vector<double> points;
            for (const Cell &c : result.paths[i])
            {
                points.push_back(c.x + 0.5);
                points.push_back(c.y + 0.5);
            }
            plans.push_back(nlohmann::ordered_json::array({{{"t", 0}, {"points", points}}}));
        }
        data["tasks"] = goals;
        data["plans"] = plans;
        data["contacts"] = nlohmann::ordered_json::array();
        data["rays"] = nlohmann::ordered_json::array();
        replay::writeViewer(path, data);
    }
}  // namespace fleet
