#include "estimation/EstimationConfig.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <set>
#include <vector>

#include "core/Error.h"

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

        EstimationMode parseMode(const std::string &name, const std::string &where)
        {
            for (EstimationMode m : {EstimationMode::Off, EstimationMode::DeadReckoning, EstimationMode::Gps,
                                     EstimationMode::Paper, EstimationMode::Gated})
                if (modeName(m) == name)
                    return m;
            throw InputError(where, "unknown estimation mode '" + name +
                                        "' (expected off, dead-reckoning, gps, paper or gated)");
        }

        namespace
        {
            std::string field(const std::string &where, const std::string &name)
            {
                return where.empty() ? name : where + "." + name;
            }

            void positiveInt(int value, const std::string &where, const std::string &name)
            {
                if (value <= 0)
                    throw InputError(field(where, name), "must be a positive integer, got " + std::to_string(value));
            }

            void positive(double value, const std::string &where, const std::string &name)
            {
                if (!(value > 0.0) || !std::isfinite(value))
                    throw InputError(field(where, name), "must be a finite number > 0, got " + std::to_string(value));
            }

            void nonNegative(double value, const std::string &where, const std::string &name)
            {
                if (!(value >= 0.0) || !std::isfinite(value))
                    throw InputError(field(where, name), "must be a finite number >= 0, got " + std::to_string(value));
            }
        }  // namespace

        void validate(const EstimationConfig &c, const std::string &where)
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
                throw InputError(field(where, "lidar.weights"), "at least one weight must be positive");
            nonNegative(c.minRange, where, "lidar.min_range");
            if (c.minRange >= c.beam.maxRange)
                throw InputError(field(where, "lidar.min_range"), "must be below lidar.max_range");
            positiveInt(c.paperInterval, where, "paper.interval");
            positiveInt(c.paperBeams, where, "paper.beams");
            positive(c.paperRLidar, where, "paper.r_lidar");
            if (!(c.paperEta > 0.0 && c.paperEta <= 1.0))
                throw InputError(field(where, "paper.eta"), "must lie in (0, 1], got " + std::to_string(c.paperEta));
            positiveInt(c.gatedInterval, where, "gated.interval");
            positiveInt(c.gatedBeams, where, "gated.beams");
            positive(c.gatedRLidar, where, "gated.r_lidar");
            positive(c.gatedGate, where, "gated.gate");
            nonNegative(c.cornerMargin, where, "gated.corner_margin");
            if (!(c.minIncidence >= 0.0 && c.minIncidence < 1.0))
                throw InputError(field(where, "gated.min_incidence"), "must lie in [0, 1)");
            positive(c.recoveryGpsNis, where, "recovery.gps_nis");
            positiveInt(c.recoveryScans, where, "recovery.lidar_scans");
            nonNegative(c.recoveryHeadingVariance, where, "recovery.heading_variance");
            const Eigen::Matrix3d &P = c.initialCovariance;
            if (!P.allFinite() || (P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + P.cwiseAbs().maxCoeff()))
                throw InputError(field(where, "initial_covariance"), "must be a finite symmetric matrix");
            const Eigen::LLT<Eigen::Matrix3d> llt(P);
            if (llt.info() != Eigen::Success)
                throw InputError(field(where, "initial_covariance"), "must be positive definite");
        }

        namespace
        {
            /** Reads typed values from one mapping, naming the field and line in every error. */
            class Reader
            {
            public:
                Reader(const YAML::Node &node, std::string where) : node_(node), where_(std::move(where))
                {
                }

                std::string at(const YAML::Node &n, const std::string &name) const
                {
                    const std::string f = field(where_, name);
                    return n.Mark().line >= 0 ? f + " (line " + std::to_string(n.Mark().line + 1) + ")" : f;
                }

                void onlyKeys(const std::vector<std::string> &known) const
                {
                    if (!node_.IsMap())
                        throw InputError(where_, "must be a mapping");
                    const std::set<std::string> allowed(known.begin(), known.end());
                    for (const auto &kv : node_)
                    {
                        const std::string key = kv.first.as<std::string>();
                        if (!allowed.count(key))
                            throw InputError(at(kv.first, key), "unknown key");
                    }
                }

                Reader sub(const std::string &key) const
                {
                    return Reader(node_[key], field(where_, key));
                }
                bool has(const std::string &key) const
                {
                    return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
                }

                void number(const std::string &key, double &out) const
                {
                    if (!has(key))
                        return;
                    const YAML::Node n = node_[key];
                    try
                    {
                        out = n.as<double>();
                    }
                    catch (const YAML::Exception &)
                    {
                        throw InputError(at(n, key), "must be a number");
                    }
                }

                void integer(const std::string &key, int &out) const
                {
                    if (!has(key))
                        return;
                    const YAML::Node n = node_[key];
                    try
                    {
                        out = n.as<int>();
                    }
                    catch (const YAML::Exception &)
                    {
                        throw InputError(at(n, key), "must be an integer");
                    }
                }

                void flag(const std::string &key, bool &out) const
                {
                    if (!has(key))
                        return;
                    const YAML::Node n = node_[key];
                    try
                    {
                        out = n.as<bool>();
                    }
                    catch (const YAML::Exception &)
                    {
                        throw InputError(at(n, key), "must be true or false");
                    }
                }

                std::vector<double> numbers(const std::string &key) const
                {
                    const YAML::Node n = node_[key];
                    if (!n.IsSequence())
                        throw InputError(at(n, key), "must be a list of numbers");
                    std::vector<double> out;
                    for (const auto &item : n)
                    {
                        try
                        {
                            out.push_back(item.as<double>());
                        }
                        catch (const YAML::Exception &)
                        {
                            throw InputError(at(item, key), "must be a list of numbers");
                        }
                    }
                    return out;
                }

                std::string text(const std::string &key) const
                {
                    return node_[key].as<std::string>();
                }
                const std::string &where() const
                {
                    return where_;
                }

            private:
                YAML::Node node_;
                std::string where_;
            };

            Eigen::Matrix3d readCovariance(const Reader &r)
            {
                const std::vector<double> v = r.numbers("initial_covariance");
                Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
                if (v.size() == 3)
                    P.diagonal() << v[0], v[1], v[2];
                else if (v.size() == 9)
                    for (int i = 0; i < 9; ++i)
                        P(i / 3, i % 3) = v[static_cast<std::size_t>(i)];
                else
                    throw InputError(field(r.where(), "initial_covariance"),
                                     "expected 3 variances (diagonal) or 9 entries (row-major 3x3)");
                return P;
            }
        }  // namespace

        EstimationConfig fromYaml(const YAML::Node &node, const std::string &where)
        {
            EstimationConfig c;
            if (!node.IsDefined() || node.IsNull())
                return c;
            const Reader r(node, where);
            r.onlyKeys({"mode", "initial_covariance", "gps", "lidar", "paper", "gated", "recovery"});
            if (r.has("mode"))
                c.mode = parseMode(r.text("mode"), field(where, "mode"));
            if (r.has("initial_covariance"))
                c.initialCovariance = readCovariance(r);
            if (r.has("gps"))
            {
                const Reader g = r.sub("gps");
                g.onlyKeys({"interval", "sigma"});
                g.integer("interval", c.gpsInterval);
                g.number("sigma", c.gpsSigma);
            }
            if (r.has("lidar"))
            {
                const Reader l = r.sub("lidar");
                l.onlyKeys({"beams", "max_range", "min_range", "sigma_hit", "lambda_short", "weights"});
                l.integer("beams", c.beams);
                l.number("max_range", c.beam.maxRange);
                l.number("min_range", c.minRange);
                l.number("sigma_hit", c.beam.sigmaHit);
                l.number("lambda_short", c.beam.lambdaShort);
                if (l.has("weights"))
                {
                    const Reader w = l.sub("weights");
                    w.onlyKeys({"hit", "short", "max", "rand"});
                    w.number("hit", c.beam.zHit);
                    w.number("short", c.beam.zShort);
                    w.number("max", c.beam.zMax);
                    w.number("rand", c.beam.zRand);
                }
            }
            // The gated filter's R_lidar follows sigma_hit unless it is set explicitly.
            c.gatedRLidar = c.beam.sigmaHit * c.beam.sigmaHit;
            if (r.has("paper"))
            {
                const Reader p = r.sub("paper");
                p.onlyKeys({"interval", "beams", "r_lidar", "eta"});
                p.integer("interval", c.paperInterval);
                p.integer("beams", c.paperBeams);
                p.number("r_lidar", c.paperRLidar);
                p.number("eta", c.paperEta);
            }
            if (r.has("gated"))
            {
                const Reader g = r.sub("gated");
                g.onlyKeys({"interval", "beams", "r_lidar", "gate", "corner_margin", "min_incidence"});
                g.integer("interval", c.gatedInterval);
                g.integer("beams", c.gatedBeams);
                g.number("r_lidar", c.gatedRLidar);
                g.number("gate", c.gatedGate);
                g.number("corner_margin", c.cornerMargin);
                g.number("min_incidence", c.minIncidence);
            }
            if (r.has("recovery"))
            {
                const Reader v = r.sub("recovery");
                v.onlyKeys({"enabled", "gps_nis", "lidar_scans", "heading_variance"});
                v.flag("enabled", c.recovery);
                v.number("gps_nis", c.recoveryGpsNis);
                v.integer("lidar_scans", c.recoveryScans);
                v.number("heading_variance", c.recoveryHeadingVariance);
            }
            validate(c, where);
            return c;
        }
    }  // namespace estimation
}  // namespace fleet
