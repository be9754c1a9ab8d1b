#include "estimation/LidarFusion.h"

#include <algorithm>
#include <cmath>

#include "estimation/RangeJacobian.h"

namespace fleet
{
    namespace estimation
    {
        LidarFusion::LidarFusion(const LidarFusionParams &params, const RayCaster &caster, const BeamPattern &pattern,
                                 const BeamModel *model)
            : params_(params), caster_(&caster), pattern_(&pattern), model_(model)
        {
        }

        namespace
        {
            /** Integrals of nu^k exp(-l nu) over [a, b] for k = 0, 1, 2, from the antiderivatives. */
            void exponentialMoments(double l, double a, double b, double out[3])
            {
                auto prim = [l](double v, double r[3])
                {
                    const double e = -std::exp(-l * v);
                    r[0] = e / l;
                    r[1] = e * (v / l + 1.0 / (l * l));
                    r[2] = e * (v * v / l + 2.0 * v / (l * l) + 2.0 / (l * l * l));
                };
                double pa[3], pb[3];
                prim(a, pa);
                prim(b, pb);
                for (int k = 0; k < 3; ++k)
                    out[k] = pb[k] - pa[k];
            }
        }  // namespace

        GateMoments gatedInnovationMoments(const BeamModel &model, double h, double S, double gate)
        {
            // True returns: N(0, S) cut to [-h, z_max - h] and renormalised there, as the sensor draws them
            // (a true return near z_max reads short on average), then restricted to the gate |nu| <= g sqrt(S).
            const double g = std::sqrt(gate);
            const double sq = std::sqrt(S);
            const double zMax = model.params().maxRange;
            const auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
            const auto pdf = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI); };
            const double lo = std::max(-g, -h / sq), hi = std::min(g, (zMax - h) / sq);
            const double norm = cdf((zMax - h) / sq) - cdf(-h / sq);
            double hitMass = 0.0, hitFirst = 0.0, hitSecond = 0.0;
            if (hi > lo && norm > 0.0)
            {
                // Mass, mean and second moment of the standard normal on [lo, hi], scaled to N(0, S).
                const double z = cdf(hi) - cdf(lo);
                hitMass = model.weightHit() * z / norm;
                hitFirst = hitMass * sq * (pdf(lo) - pdf(hi)) / z;
                hitSecond = hitMass * S * (1.0 + (lo * pdf(lo) - hi * pdf(hi)) / z);
            }
            // Short and random returns inside the window, integrated in closed form (the expected range h
            // stands in for the unknown true range). In the innovation nu = z - h the short density is
            // w_s l exp(-l h) exp(-l nu) / (1 - exp(-l h)) on [-h, 0]; the random one w_r / z_max on [-h, z_max - h).
            const double half = g * sq;
            double mass = 0.0, first = hitFirst, second = hitSecond;
            if (h > 0.0)
            {
                const double l = model.params().lambdaShort;
                const double c = model.weightShort() * l * std::exp(-l * h) / (1.0 - std::exp(-l * h));
                double m[3];
                exponentialMoments(l, std::max(-half, -h), 0.0, m);
                mass += c * m[0];
                first += c * m[1];
                second += c * m[2];
            }
            const double a = std::max(-half, -h), b = std::min(half, zMax - h);
            if (b > a)
            {
                const double c = model.weightRand() / zMax;
                mass += c * (b - a);
                first += c * (b * b - a * a) / 2.0;
                second += c * (b * b * b - a * a * a) / 3.0;
            }
            const double total = hitMass + mass;
            GateMoments out;
            out.bias = first / total;
            out.variance = second / total - out.bias * out.bias;
            return out;
        }

        bool LidarFusion::nearFaceCorner(const RayCaster &caster, const RayHit &hit, double px, double py,
                                         double margin)
        {
            const bool vertical = hit.normalX != 0;  // the face is a vertical line x = const
            const double along = vertical ? py - hit.cellY : px - hit.cellX;
            for (int end = 0; end < 2; ++end)
            {
                const double distance = end == 0 ? along : 1.0 - along;
                if (distance >= margin)
                    continue;
                const int step = end == 0 ? -1 : 1;
                const int nx = vertical ? hit.cellX : hit.cellX + step;
                const int ny = vertical ? hit.cellY + step : hit.cellY;
                // The face continues flat past this end only if the next cell along it is blocked and the
                // cell in front of that one (on the ray's side) is free.
                if (!caster.blocked(nx, ny) || caster.blocked(nx + hit.normalX, ny + hit.normalY))
                    return true;
            }
            return false;
        }

        bool LidarFusion::usable(const RayHit &hit, double reading, double nd) const
        {
            // Beams that hit nothing (in prediction or in the reading) or are too close carry no usable range.
            if (!hit.hit || hit.inside || !(reading < caster_->maxRange()))
                return false;
            // A prediction too close is dropped in both modes. A reading too close is dropped only in paper
            // mode: dropping readings by their value censors the beams that see a wall near the robot (at 0.4
            // cells with sigma_hit 0.2, a third of them) and the survivors read long, so the belief drifts away
            // from the wall while the robot drives towards it.
            if (hit.range < params_.minRange)
                return false;
            if (params_.mode == LidarFusionMode::Paper && reading < params_.minRange)
                return false;
            if (std::abs(nd) < 1e-9)
                return false;
            return true;
        }

        LidarFusionReport LidarFusion::fuse(Ekf &ekf, const std::vector<double> &readings)
        {
            const int n = pattern_->size();
            predicted_.resize(static_cast<std::size_t>(n));
            const Pose mu = ekf.pose();
            caster_->scan(mu, *pattern_, predicted_.data());
            const Eigen::Matrix3d &P = ekf.covariance();
            const double c = std::cos(mu.theta);
            const double s = std::sin(mu.theta);
            const double sigmaPosition = std::sqrt(std::max(0.0, P(0, 0) + P(1, 1)));
            const double sigmaHeading = std::sqrt(std::max(0.0, P(2, 2)));
            candidates_.clear();
            for (int k = 0; k < n; ++k)
            {
                const RayHit &hit = predicted_[static_cast<std::size_t>(k)];
                const double z = readings[static_cast<std::size_t>(k)];
                double dx, dy;
                RayCaster::beamDirection(c, s, *pattern_, k, dx, dy);
                const double nd = hit.normalX * dx + hit.normalY * dy;
                if (!usable(hit, z, nd))
                    continue;
                if (params_.mode == LidarFusionMode::Gated)
                {
                    if (hit.corner || std::abs(nd) < params_.minIncidence)
                        continue;
                    // Where the hit point may lie under the current uncertainty, projected onto the face.
                    const double spread = (sigmaPosition + hit.range * sigmaHeading) / std::abs(nd);
                    const double margin = params_.cornerMargin + 3.0 * spread;
                    if (nearFaceCorner(*caster_, hit, mu.x + hit.range * dx, mu.y + hit.range * dy, margin))
                        continue;
                }
                Candidate cand;
                cand.beam = k;
                cand.innovation = z - hit.range;
                cand.H = analyticRangeJacobian(hit, dx, dy);
                // Near the end of the range the true return may lie beyond z_max, where the sensor reads the
                // clamped range instead of a return: no range model holds there, so such beams are not fused.
                if (params_.mode == LidarFusionMode::Gated &&
                    hit.range + 3.0 * std::sqrt((cand.H * P).dot(cand.H)) >= caster_->maxRange())
                    continue;
                cand.r = params_.rLidar;
                candidates_.push_back(cand);
            }
            LidarFusionReport report;
            report.usable = static_cast<int>(candidates_.size());
            if (params_.mode == LidarFusionMode::Paper)
                selectPaper();
            else
                selectGated(P);
            report.gated = gatedOut_;
            report.fused = static_cast<int>(selected_.size());
            if (selected_.empty())
                return report;
            const int m = report.fused;
            Eigen::VectorXd y(m);
            Eigen::MatrixXd H(m, 3);
            for (int i = 0; i < m; ++i)
            {
                y(i) = selected_[static_cast<std::size_t>(i)].innovation;
                H.row(i) = selected_[static_cast<std::size_t>(i)].H;
            }
            Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
            for (int i = 0; i < m; ++i)
                R(i, i) = selected_[static_cast<std::size_t>(i)].r;
            const double eta = params_.mode == LidarFusionMode::Paper ? params_.eta : 1.0;
            report.nis = ekf.update(y, H, R, eta);
            return report;
        }

        void LidarFusion::selectPaper()
        {
            gatedOut_ = 0;
            selected_ = candidates_;
            // The largest |z_k - h_k| first; ties by beam index, so the choice is deterministic.
            std::stable_sort(selected_.begin(), selected_.end(),
                             [](const Candidate &a, const Candidate &b)
                             { return std::abs(a.innovation) > std::abs(b.innovation); });
            if (static_cast<int>(selected_.size()) > params_.maxBeams)
                selected_.resize(static_cast<std::size_t>(params_.maxBeams));
        }

        void LidarFusion::selectGated(const Eigen::Matrix3d &P)
        {
            gatedOut_ = 0;
            selected_.clear();
            // Gate each beam on its own normalised innovation against chi^2(1), before any selection.
            std::size_t kept = 0;
            for (std::size_t i = 0; i < candidates_.size(); ++i)
            {
                Candidate cand = candidates_[i];
                const double hph = (cand.H * P).dot(cand.H);
                const double S = hph + cand.r;
                if (cand.innovation * cand.innovation / S > params_.gate)
                {
                    ++gatedOut_;
                    continue;
                }
                if (model_)
                {
                    // Short and random returns inside the gate are not true hits: match the first two moments
                    // of what the gate lets through, so they neither bias the update nor make it overconfident.
                    const double expected = predicted_[static_cast<std::size_t>(cand.beam)].range;
                    const GateMoments gm = gatedInnovationMoments(*model_, expected, S, params_.gate);
                    cand.innovation -= gm.bias;
                    cand.r = std::max(cand.r, gm.variance - hph);
                }
                candidates_[kept++] = cand;
            }
            candidates_.resize(kept);
            // Greedy D-optimal choice: each round takes the beam whose range is most uncertain relative to its
            // noise under the covariance left by the beams already taken (largest log-det reduction).
            Eigen::Matrix3d Pc = P;
            std::vector<bool> taken(candidates_.size(), false);
            for (int round = 0; round < params_.maxBeams; ++round)
            {
                int best = -1;
                double bestGain = 0.0;
                for (std::size_t i = 0; i < candidates_.size(); ++i)
                {
                    if (taken[i])
                        continue;
                    const double gain = (candidates_[i].H * Pc).dot(candidates_[i].H) / candidates_[i].r;
                    if (best < 0 || gain > bestGain)
                    {
                        best = static_cast<int>(i);
                        bestGain = gain;
                    }
                }
                if (best < 0)
                    break;
                taken[static_cast<std::size_t>(best)] = true;
                const Candidate &chosen = candidates_[static_cast<std::size_t>(best)];
                const Eigen::Vector3d Ph = Pc * chosen.H.transpose();
                Pc -= Ph * Ph.transpose() / (chosen.H.dot(Ph) + chosen.r);
                selected_.push_back(candidates_[static_cast<std::size_t>(best)]);
            }
        }
    }  // namespace estimation
}  // namespace fleet
