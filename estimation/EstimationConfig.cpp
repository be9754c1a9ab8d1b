#include "estimation/EstimationConfig.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

#include "core/Error.h"
#include "core/io/YamlFields.h"

namespace fleet
{
    namespace estimation
    {
        std::string modeName(EstimationMode mode)
        {
            switch (mode)
            {
                case EstimationMode::Off:
                    return "off";
                case EstimationMode::DeadReckoning:
                    return "dead-reckoning";
                case EstimationMode::Gps:
                    return "gps";
                case EstimationMode::Paper:
                    return "paper";
                case EstimationMode::Gated:
                    return "gated";
            }
            return "?";
        }

        namespace
        {
            const std::vector<std::pair<std::string, EstimationMode>> &modes()
            {
                static const std::vector<std::pair<std::string, EstimationMode>> all = []
                {
                    std::vector<std::pair<std::string, EstimationMode>> named;
                    for (EstimationMode m : {EstimationMode::Off, EstimationMode::DeadReckoning, EstimationMode::Gps,
                                             EstimationMode::Paper, EstimationMode::Gated})
                        named.emplace_back(modeName(m), m);
                    return named;
                }();
                return all;
            }
        }  // namespace

        EstimationMode parseMode(const std::string &name, const std::string &where)
        {
            for (const auto &[n, m] : modes())
                if (n == name)
                    return m;
            throw InputError(
                where, "unknown estimation mode '" + name + "' (expected off, dead-reckoning, gps, paper or gated)");
        }

        namespace
        {
            using Locate = std::function<std::string(const std::string &field)>;

            std::string number(double v)
            {
                std::ostringstream s;
                s << v;
                return s.str();
            }

            void positiveInt(int value, const Locate &where, const std::string &name)
            {
                if (value <= 0 || value > kMaxCount)
                    throw InputError(where(name), "must be an integer in [1, " + std::to_string(kMaxCount) + "], got " +
                                                      std::to_string(value));
            }

            void positive(double value, const Locate &where, const std::string &name)
            {
                if (!(value > 0.0) || !(value <= kMaxMagnitude))
                    throw InputError(where(name),
                                     "must be a number in (0, " + number(kMaxMagnitude) + "], got " + number(value));
            }

            void nonNegative(double value, const Locate &where, const std::string &name)
            {
                if (!(value >= 0.0) || !(value <= kMaxMagnitude))
                    throw InputError(where(name),
                                     "must be a number in [0, " + number(kMaxMagnitude) + "], got " + number(value));
            }
        }  // namespace

        void validate(const EstimationConfig &c, const std::string &where)
        {
            validate(c, [&where](const std::string &field) { return YamlFields::join(where, field); });
        }

        void validate(const EstimationConfig &c, const std::function<std::string(const std::string &)> &where)
        {
            positiveInt(c.gpsInterval, where, "gps.interval");
            positive(c.gpsSigma, where, "gps.sigma");
            positiveInt(c.beams, where, "lidar.beams");
            positive(c.beam.maxRange, where, "lidar.max_range");
            positive(c.beam.sigmaHit, where, "lidar.sigma_hit");
            positive(c.beam.lambdaShort, where, "lidar.lambda_short");
            nonNegative(c.beam.zHit, where, "lidar.weights.hit");
            nonNegative(c.beam.zShort, where, "lidar.weights.short");
            nonNegative(c.beam.zMax, where, "lidar.weights.max");
            nonNegative(c.beam.zRand, where, "lidar.weights.rand");
            if (!(c.beam.zHit + c.beam.zShort + c.beam.zMax + c.beam.zRand > 0.0))
                throw InputError(where("lidar.weights"), "at least one weight must be positive");
            nonNegative(c.minRange, where, "lidar.min_range");
            if (c.minRange >= c.beam.maxRange)
                throw InputError(where("lidar.min_range"), "must be below lidar.max_range");
            positiveInt(c.paperInterval, where, "paper.interval");
            positiveInt(c.paperBeams, where, "paper.beams");
            positive(c.paperRLidar, where, "paper.r_lidar");
            if (!(c.paperEta > 0.0 && c.paperEta <= 1.0))
                throw InputError(where("paper.eta"), "must lie in (0, 1], got " + number(c.paperEta));
            positiveInt(c.gatedInterval, where, "gated.interval");
            positiveInt(c.gatedBeams, where, "gated.beams");
            positive(c.gatedRLidar, where, "gated.r_lidar");
            positive(c.gatedGate, where, "gated.gate");
            nonNegative(c.cornerMargin, where, "gated.corner_margin");
            if (!(c.minIncidence >= 0.0 && c.minIncidence < 1.0))
                throw InputError(where("gated.min_incidence"), "must lie in [0, 1)");
            positive(c.maxSecondOrder, where, "gated.max_second_order");
            positive(c.recoveryGpsNis, where, "recovery.gps_nis");
            positiveInt(c.recoveryGpsFixes, where, "recovery.gps_fixes");
            positiveInt(c.recoveryScans, where, "recovery.lidar_scans");
            nonNegative(c.recoveryHeadingVariance, where, "recovery.heading_variance");
            const Eigen::Matrix3d &P = c.initialCovariance;
            if (!P.allFinite() || !(P.cwiseAbs().maxCoeff() <= kMaxInitialVariance))
                throw InputError(where("initial_covariance"), "entries must be finite numbers in [-" +
                                                                  number(kMaxInitialVariance) + ", " +
                                                                  number(kMaxInitialVariance) + "]");
            if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + P.cwiseAbs().maxCoeff()))
                throw InputError(where("initial_covariance"), "must be a symmetric matrix");
            const Eigen::LLT<Eigen::Matrix3d> llt(P);
            if (llt.info() != Eigen::Success)
                throw InputError(where("initial_covariance"), "must be positive definite");
        }

        EstimationConfig fromYaml(const YAML::Node &node, const std::string &file, const std::string &path)
        {
            EstimationConfig c;
            if (!node.IsDefined() || node.IsNull())
                return c;
            const YamlFields f(file);
            f.onlyKeys(node, path, {"mode", "initial_covariance", "gps", "lidar", "paper", "gated", "recovery"});
            // Values are read by type here; their ranges are validate()'s, located at the node that set them.
            auto section = [&](const YAML::Node &parent, const std::string &parentPath, const std::string &key,
                               const std::vector<std::string> &known)
            {
                const YAML::Node n = f.child(parent, key, YamlFields::join(parentPath, key), false);
                f.onlyKeys(n, YamlFields::join(parentPath, key), known);
                return n;
            };
            auto number =
                [&](const YAML::Node &parent, const std::string &parentPath, const std::string &key, double &out)
            {
                if (const YAML::Node n = f.child(parent, key, YamlFields::join(parentPath, key), false); n.IsDefined())
                    out = f.number(n, YamlFields::join(parentPath, key));
            };
            auto integer =
                [&](const YAML::Node &parent, const std::string &parentPath, const std::string &key, int &out)
            {
                if (const YAML::Node n = f.child(parent, key, YamlFields::join(parentPath, key), false); n.IsDefined())
                    out = f.integer(n, YamlFields::join(parentPath, key));
            };
            if (const YAML::Node mode = f.child(node, "mode", YamlFields::join(path, "mode"), false); mode.IsDefined())
                c.mode = f.choice(mode, YamlFields::join(path, "mode"), modes());
            if (const YAML::Node cov =
                    f.child(node, "initial_covariance", YamlFields::join(path, "initial_covariance"), false);
                cov.IsDefined())
            {
                const std::string p = YamlFields::join(path, "initial_covariance");
                const std::vector<double> v = f.numbers(cov, p, 0, -kMaxInitialVariance, kMaxInitialVariance);
                if (v.size() == 3)
                    c.initialCovariance = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
                else if (v.size() == 9)
                    for (int i = 0; i < 9; ++i)
                        c.initialCovariance(i / 3, i % 3) = v[static_cast<std::size_t>(i)];
                else
                    f.fail(cov, p,
                           "expected 3 variances (diagonal) or 9 entries (row-major 3x3), got " +
                               std::to_string(v.size()));
            }
            const std::string gpsPath = YamlFields::join(path, "gps");
            const YAML::Node gps = section(node, path, "gps", {"interval", "sigma"});
            integer(gps, gpsPath, "interval", c.gpsInterval);
            number(gps, gpsPath, "sigma", c.gpsSigma);
            const std::string lidarPath = YamlFields::join(path, "lidar");
            const YAML::Node lidar = section(
                node, path, "lidar", {"beams", "max_range", "min_range", "sigma_hit", "lambda_short", "weights"});
            integer(lidar, lidarPath, "beams", c.beams);
            number(lidar, lidarPath, "max_range", c.beam.maxRange);
            number(lidar, lidarPath, "min_range", c.minRange);
            number(lidar, lidarPath, "sigma_hit", c.beam.sigmaHit);
            number(lidar, lidarPath, "lambda_short", c.beam.lambdaShort);
            const std::string weightsPath = YamlFields::join(lidarPath, "weights");
            const YAML::Node weights = section(lidar, lidarPath, "weights", {"hit", "short", "max", "rand"});
            number(weights, weightsPath, "hit", c.beam.zHit);
            number(weights, weightsPath, "short", c.beam.zShort);
            number(weights, weightsPath, "max", c.beam.zMax);
            number(weights, weightsPath, "rand", c.beam.zRand);
            // The gated filter's R_lidar follows sigma_hit unless it is set explicitly.
            c.gatedRLidar = c.beam.sigmaHit * c.beam.sigmaHit;
            const std::string paperPath = YamlFields::join(path, "paper");
            const YAML::Node paper = section(node, path, "paper", {"interval", "beams", "r_lidar", "eta"});
            integer(paper, paperPath, "interval", c.paperInterval);
            integer(paper, paperPath, "beams", c.paperBeams);
            number(paper, paperPath, "r_lidar", c.paperRLidar);
            number(paper, paperPath, "eta", c.paperEta);
            const std::string gatedPath = YamlFields::join(path, "gated");
            const YAML::Node gated =
                section(node, path, "gated",
                        {"interval", "beams", "r_lidar", "gate", "corner_margin", "min_incidence", "max_second_order"});
            integer(gated, gatedPath, "interval", c.gatedInterval);
            integer(gated, gatedPath, "beams", c.gatedBeams);
            number(gated, gatedPath, "r_lidar", c.gatedRLidar);
            number(gated, gatedPath, "gate", c.gatedGate);
            number(gated, gatedPath, "corner_margin", c.cornerMargin);
            number(gated, gatedPath, "min_incidence", c.minIncidence);
            number(gated, gatedPath, "max_second_order", c.maxSecondOrder);
            const std::string recoveryPath = YamlFields::join(path, "recovery");
            const YAML::Node recovery =
                section(node, path, "recovery", {"enabled", "gps_nis", "gps_fixes", "lidar_scans", "heading_variance"});
            c.recovery = f.boolean(recovery, "enabled", YamlFields::join(recoveryPath, "enabled"), c.recovery);
            number(recovery, recoveryPath, "gps_nis", c.recoveryGpsNis);
            integer(recovery, recoveryPath, "gps_fixes", c.recoveryGpsFixes);
            integer(recovery, recoveryPath, "lidar_scans", c.recoveryScans);
            number(recovery, recoveryPath, "heading_variance", c.recoveryHeadingVariance);
            // A value out of range is reported at the deepest node of its field's path that the section has (the
            // field itself, or the section that left it at a default another field made invalid).
            validate(c,
                     [&](const std::string &field)
                     {
                         YAML::Node at = node;  // rebound with reset(): assignment would rewrite the document
                         std::string rest = field;
                         for (auto dot = rest.find('.'); at.IsMap(); dot = rest.find('.'))
                         {
                             const YAML::Node next = static_cast<const YAML::Node &>(at)[rest.substr(0, dot)];
                             if (!next.IsDefined())
                                 break;
                             at.reset(next);
                             if (dot == std::string::npos)
                                 break;
                             rest.erase(0, dot + 1);
                         }
                         return f.where(at, YamlFields::join(path, field));
                     });
            return c;
        }
    }  // namespace estimation
}  // namespace fleet
