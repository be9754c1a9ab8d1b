#include "bench/report/Replay.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "bench/report/ReplayData.h"

namespace fleet
{
    namespace
    {
        constexpr double kChi2Two95 = 5.991;  // 95 % quantile of chi-square with 2 degrees of freedom
    }                                         // namespace

    ReplayRecorder::ReplayRecorder(const World &world, int maxSteps, int rayRobots, std::size_t maxSamples)
        : world_(world), robots_(world.robotCount()), rayRobots_(std::min(rayRobots, world.robotCount()))
    {
        const std::size_t perFrame = static_cast<std::size_t>(std::max(1, robots_));
        const std::size_t frames = std::max<std::size_t>(1, maxSamples / perFrame);
        stride_ =
            static_cast<int>(std::max<std::size_t>(1, (static_cast<std::size_t>(maxSteps) + frames - 1) / frames));
        stepPoses_.resize(static_cast<std::size_t>(robots_));
        serviceStart_.assign(world.tasks.size(), -1.0);
        serviceEnd_.assign(world.tasks.size(), -1.0);
        servedBy_.assign(world.tasks.size(), -1);
        // frame 0: the start poses, before the first step
        frameTimes_.push_back(0.0);
        const double ps = replay::positionScale(world.grid.width(), world.grid.height());
        for (const Pose &p : world.starts)
        {
            const std::int16_t v[replay::kFields] = {replay::clamp16(p.x * ps),
                                                     replay::clamp16(p.y * ps),
                                                     replay::clamp16(p.theta * replay::kAngleScale),
                                                     replay::clamp16(p.x * ps),
                                                     replay::clamp16(p.y * ps),
                                                     0,
                                                     0,
                                                     0,
                                                     0,
                                                     -1};
            frames_.insert(frames_.end(), v, v + replay::kFields);
        }
        rays_.emplace_back();
    }

    void ReplayRecorder::record(const TraceRow &row)
    {
        if (row.step != lastStep_)
        {
            lastStep_ = row.step;
            rowsInStep_ = 0;
            if ((row.step + 1) % stride_ == 0)
            {
                frameTimes_.push_back(row.time);
                frames_.resize(frames_.size() + static_cast<std::size_t>(robots_) * replay::kFields, 0);
                rays_.emplace_back();
            }
        }
        const auto i = static_cast<std::size_t>(row.robot);
        stepPoses_[i] = row.truth;
        if (row.task >= 0 && row.activity == RobotActivity::Serving)
        {
            const auto j = static_cast<std::size_t>(row.task);
            if (serviceStart_[j] < 0)
                serviceStart_[j] = row.time;
            serviceEnd_[j] = row.time;
            servedBy_[j] = row.robot;
        }
        if (row.reverted)
            contacts_.push_back({row.time, row.robot, -1, row.truth.x, row.truth.y});
        if ((row.step + 1) % stride_ == 0)
        {
            const double ps = replay::positionScale(world_.grid.width(), world_.grid.height());
            const Eigen::Matrix2d p = row.belief.covariance.topLeftCorner<2, 2>();
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(p);
            const Eigen::Vector2d l = eig.eigenvalues().cwiseMax(0.0);
            const Eigen::Vector2d major = eig.eigenvectors().col(1);
            const std::int16_t v[replay::kFields] = {
                replay::clamp16(row.truth.x * ps),
                replay::clamp16(row.truth.y * ps),
                replay::clamp16(row.truth.theta * replay::kAngleScale),
                replay::clamp16(row.belief.mean.x() * ps),
                replay::clamp16(row.belief.mean.y() * ps),
                replay::clamp16(std::sqrt(kChi2Two95 * l(1)) * replay::kAxisScale),
                replay::clamp16(std::sqrt(kChi2Two95 * l(0)) * replay::kAxisScale),
                replay::clamp16(std::atan2(major.y(), major.x()) * replay::kAngleScale),
                static_cast<std::int16_t>(row.activity),
                replay::clamp16(row.task)};
            std::copy(v, v + replay::kFields,
                      frames_.end() - static_cast<std::ptrdiff_t>((robots_ - row.robot) * replay::kFields));
            if (row.robot < rayRobots_)
            {
                auto &r = rays_.back();
                r.push_back(static_cast<float>(row.robot));
                r.push_back(static_cast<float>(row.scan.size()));
                for (const Vec2 &e : row.scan)
                {
                    r.push_back(static_cast<float>(e.x));
                    r.push_back(static_cast<float>(e.y));
                }
            }
        }
        if (++rowsInStep_ == robots_)
            recordContacts(row.step);
    }

    void ReplayRecorder::recordContacts(int step)
    {
        // Robot-robot contacts as the episode counts them (a pair's separation falling below delta_min), found
        // through a bucket grid of delta_min-sized cells so that large fleets stay linear.
        const double d = world_.scenario.limits.deltaMin;
        const double time = (step + 1) * world_.scenario.dt;
        std::map<std::pair<long, long>, std::vector<int>> buckets;
        for (int i = 0; i < robots_; ++i)
        {
            const Pose &p = stepPoses_[static_cast<std::size_t>(i)];
            buckets[{static_cast<long>(std::floor(p.x / d)), static_cast<long>(std::floor(p.y / d))}].push_back(i);
        }
        std::set<std::size_t> close;
        for (const auto &[key, members] : buckets)
            for (long dx = -1; dx <= 1; ++dx)
                for (long dy = -1; dy <= 1; ++dy)
                {
                    const auto it = buckets.find({key.first + dx, key.second + dy});
                    if (it == buckets.end())
                        continue;
                    for (int a : members)
                        for (int b : it->second)
                        {
                            if (a >= b)
                                continue;
                            const Pose &pa = stepPoses_[static_cast<std::size_t>(a)];
                            const Pose &pb = stepPoses_[static_cast<std::size_t>(b)];
                            if (std::hypot(pa.x - pb.x, pa.y - pb.y) >= d)
                                continue;
                            const std::size_t k = static_cast<std::size_t>(a) * static_cast<std::size_t>(robots_) +
                                                  static_cast<std::size_t>(b);
                            close.insert(k);
                            if (!inContact_.count(k))
                                contacts_.push_back({time, a, b, 0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)});
                        }
                }
        inContact_.swap(close);
    }

    void ReplayRecorder::write(const std::string &path, const EpisodeResult &result, const std::string &title,
                               const ReplayRegions *regions) const
    {
        nlohmann::ordered_json data;
        data["kind"] = "episode";
        data["title"] = title;
        data["map"] = replay::mapJson(world_.grid, &world_.planning);
        if (regions && !regions->regionOfCell.empty())
        {
            std::vector<std::int16_t> ids;
            for (int r : regions->regionOfCell)
                ids.push_back(replay::clamp16(r));
            data["map"]["regions"] = replay::base64Int16(ids);
        }
        data["robots"] = robots_;
        data["radius"] = world_.scenario.limits.radius;
        data["deltaMin"] = world_.scenario.limits.deltaMin;
        data["positionScale"] = replay::positionScale(world_.grid.width(), world_.grid.height());
        data["angleScale"] = replay::kAngleScale;
        data["axisScale"] = replay::kAxisScale;
        data["fields"] = replay::kFields;
        data["activities"] = {"idle", "moving", "waiting", "serving"};
        data["frameTimes"] = frameTimes_;
        data["frames"] = replay::base64Int16(frames_);
        data["duration"] = result.metrics.steps * world_.scenario.dt;
        nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
        for (std::size_t j = 0; j < world_.tasks.size(); ++j)
        {
            const Task &t = world_.tasks[j];
            const TaskStatus s = j < result.taskStatus.size() ? result.taskStatus[j] : TaskStatus::Open;
            tasks.push_back({{"id", t.id},
                             {"x", t.cell.x},
                             {"y", t.cell.y},
                             {"release", replay::round3(t.release)},
                             {"deadline", replay::round3(t.deadline)},
                             {"duration", replay::round3(t.duration)},
                             {"utility", replay::round3(t.utility)},
                             {"success", replay::round3(t.success)},
                             {"status", toString(s)},
                             {"robot", servedBy_[j]},
                             {"serviceStart", replay::round3(serviceStart_[j])},
                             {"serviceEnd", replay::round3(serviceEnd_[j])}});
        }
        data["tasks"] = tasks;
        nlohmann::ordered_json plans = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < result.plans.size(); ++i)
        {
            nlohmann::ordered_json list = nlohmann::ordered_json::array();
            for (std::size_t k = 0; k < result.plans[i].size(); ++k)
            {
                std::vector<double> points;
                for (const Vec2 &w : result.plans[i][k].waypoints)
                {
                    points.push_back(replay::round3(w.x));
                    points.push_back(replay::round3(w.y));
                }
                const int step = k < result.planSteps[i].size() ? result.planSteps[i][k] : 0;
                list.push_back({{"t", replay::round3(step * world_.scenario.dt)}, {"points", points}});
            }
            plans.push_back(list);
        }
        data["plans"] = plans;
        nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
        for (const Contact &c : contacts_)
            contacts.push_back({replay::round3(c.time), c.a, c.b, replay::round3(c.x), replay::round3(c.y)});
        data["contacts"] = contacts;
        nlohmann::ordered_json rays = nlohmann::ordered_json::array();
        for (const auto &frame : rays_)
        {
            std::vector<double> values;
            for (float v : frame)
                values.push_back(std::round(v * 100.0) / 100.0);
            rays.push_back(values);
        }
        data["rays"] = rays;
        replay::writeViewer(path, data);
    }
}  // namespace fleet
