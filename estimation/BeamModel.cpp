#include "estimation/BeamModel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.h"
#include "core/Random.h"

namespace fleet
{
    namespace estimation
    {
        namespace
        {
            void requireNonNegative(double value, const std::string &field)
            {
                if (!(value >= 0.0) || !std::isfinite(value))
                    throw InputError(field, "must be a finite number >= 0, got " + std::to_string(value));
            }

            void requirePositive(double value, const std::string &field)
            {
                if (!(value > 0.0) || !std::isfinite(value))
                    throw InputError(field, "must be a finite number > 0, got " + std::to_string(value));
            }

            double normalCdf(double u)
            {
                return 0.5 * std::erfc(-u / std::sqrt(2.0));
            }
        }  // namespace

        BeamModel::BeamModel(const BeamModelParams &params) : params_(params)
        {
            requireNonNegative(params.zHit, "lidar.weights.hit");
            requireNonNegative(params.zShort, "lidar.weights.short");
            requireNonNegative(params.zMax, "lidar.weights.max");
            requireNonNegative(params.zRand, "lidar.weights.rand");
            requirePositive(params.sigmaHit, "lidar.sigma_hit");
            requirePositive(params.lambdaShort, "lidar.lambda_short");
            requirePositive(params.maxRange, "lidar.max_range");
            requirePositive(params.maxWidth, "lidar.max_width");
            if (params.maxWidth > params.maxRange)
                throw InputError("lidar.max_width", "must not exceed lidar.max_range");
            const double sum = params.zHit + params.zShort + params.zMax + params.zRand;
            if (!(sum > 0.0))
                throw InputError("lidar.weights", "at least one weight must be positive");
            wHit_ = params.zHit / sum;
            wShort_ = params.zShort / sum;
            wMax_ = params.zMax / sum;
            wRand_ = params.zRand / sum;
        }

        double BeamModel::hitDensity(double z, double zStar) const
        {
            const double zMax = params_.maxRange;
            const double s = params_.sigmaHit;
            if (z < 0.0 || z > zMax)
                return 0.0;
            // Normaliser of the Gaussian truncated to the sensor interval [0, z_max].
            const double mass = normalCdf((zMax - zStar) / s) - normalCdf(-zStar / s);
            const double u = (z - zStar) / s;
            return std::exp(-0.5 * u * u) / (s * std::sqrt(2.0 * M_PI) * mass);
        }

        double BeamModel::shortDensity(double z, double zStar) const
        {
            if (zStar <= 0.0 || z < 0.0 || z > zStar)
                return 0.0;
            const double l = params_.lambdaShort;
            return l * std::exp(-l * z) / (1.0 - std::exp(-l * zStar));
        }

        double BeamModel::maxDensity(double z) const
        {
            const double zMax = params_.maxRange;
            return (z >= zMax - params_.maxWidth && z <= zMax) ? 1.0 / params_.maxWidth : 0.0;
        }

        double BeamModel::randDensity(double z) const
        {
            return (z >= 0.0 && z < params_.maxRange) ? 1.0 / params_.maxRange : 0.0;
        }

        double BeamModel::density(double z, double zStar) const
        {
            return wHit_ * hitDensity(z, zStar) + wShort_ * shortDensity(z, zStar) + wMax_ * maxDensity(z) +
                   wRand_ * randDensity(z);
        }

        double BeamModel::sample(double zStar, std::mt19937_64 &rng) const
        {
            const double zMax = params_.maxRange;
            const double pick = uniform(rng, 0.0, 1.0);
            if (pick < wHit_)
            {
                // Truncated normal by rejection: z* lies in [0, z_max], so at least about half the draws land.
                for (int tries = 0; tries < 256; ++tries)
                {
                    const double z = zStar + gaussian(rng, params_.sigmaHit);
                    if (z >= 0.0 && z <= zMax)
                        return z;
                }
                return std::clamp(zStar, 0.0, zMax);
            }
            if (pick < wHit_ + wShort_)
            {
                if (zStar <= 0.0)
                    return 0.0;
                const double l = params_.lambdaShort;
                const double u = uniform(rng, 0.0, 1.0);
                // Inverse CDF of the exponential truncated to [0, z*].
                return -std::log(1.0 - u * (1.0 - std::exp(-l * zStar))) / l;
            }
            if (pick < wHit_ + wShort_ + wMax_)
                return zMax;
            return zMax * uniform(rng, 0.0, 1.0);
        }
    }  // namespace estimation
}  // namespace fleet
