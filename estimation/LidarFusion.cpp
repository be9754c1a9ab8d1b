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

        double hitProbability(const BeamModel &model, double z, double h, double nu, double S)
        {
            const double hit = model.weightHit() * std::exp(-0.5 * nu * nu / S) / std::sqrt(2.0 * M_PI * S);
            const double other =
                model.weightShort() * model.shortDensity(z, h) + model.weightRand() * model.randDensity(z);
            return hit + other > 0.0 ? hit / (hit + other) : 0.0;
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
                if (params_.mode == LidarFusionMode::Gated)
                {
                    // Near the end of the range the reading may lie beyond z_max (the true range under the prior,
                    // plus the sensor's noise), where the sensor reads the clamped range instead of a return and
                    // the returns it does give read short: no range model holds there.
                    if (hit.range + 3.0 * std::sqrt((cand.H * P).dot(cand.H) + params_.rLidar) >= caster_->maxRange())
                        continue;
                    // A beam whose range bends away from its tangent within the heading's spread (grazing and far)
                    // would be fused by the linear update as if it measured the pose far better than it does.
                    if (0.5 * rangeHeadingCurvature(hit, dx, dy) * P(2, 2) >
                        params_.maxSecondOrder * std::sqrt(params_.rLidar))
                        continue;
                }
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
            if (params_.mode == LidarFusionMode::Gated && model_)
            {
                report.nis = fuseAssociated(ekf, readings);
                return report;
            }
            const int m = report.fused;
            Eigen::VectorXd y(m);
            Eigen::MatrixXd H(m, 3);
            for (int i = 0; i < m; ++i)
            {
                y(i) = selected_[static_cast<std::size_t>(i)].innovation;
                H.row(i) = selected_[static_cast<std::size_t>(i)].H;
            }
            const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m, m) * params_.rLidar;
            const double eta = params_.mode == LidarFusionMode::Paper ? params_.eta : 1.0;
            report.nis = ekf.update(y, H, R, eta);
            return report;
        }

        double LidarFusion::fuseAssociated(Ekf &ekf, const std::vector<double> &readings) const
        {
            // One beam at a time (the readings' noises are independent), each linearised at the scan's prior mean
            // and its innovation carried to the current one; the probability that a reading is a true return is
            // judged against the belief the beams before it left.
            const Eigen::Vector3d prior = ekf.mean();
            double nis = 0.0;
            for (const Candidate &cand : selected_)
            {
                Eigen::Vector3d moved = ekf.mean() - prior;
                moved.z() = wrapAngle(moved.z());
                const double nu = cand.innovation - cand.H.dot(moved);
                const double S = (cand.H * ekf.covariance()).dot(cand.H) + params_.rLidar;
                const double h = predicted_[static_cast<std::size_t>(cand.beam)].range;
                const double beta = hitProbability(*model_, readings[static_cast<std::size_t>(cand.beam)], h, nu, S);
                nis += ekf.updateAssociated(nu, cand.H, params_.rLidar, beta);
            }
            return nis;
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
                const Candidate &cand = candidates_[i];
                const double S = (cand.H * P).dot(cand.H) + params_.rLidar;
                if (cand.innovation * cand.innovation / S > params_.gate)
                {
                    ++gatedOut_;
                    continue;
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
                    const double gain = (candidates_[i].H * Pc).dot(candidates_[i].H) / params_.rLidar;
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
                Pc -= Ph * Ph.transpose() / (chosen.H.dot(Ph) + params_.rLidar);
                selected_.push_back(candidates_[static_cast<std::size_t>(best)]);
            }
        }
    }  // namespace estimation
}  // namespace fleet
