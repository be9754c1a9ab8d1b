#ifndef FLEET_ESTIMATION_BEAMMODEL_
#define FLEET_ESTIMATION_BEAMMODEL_

#include <random>

namespace fleet
{
    namespace estimation
    {
        /** \brief Parameters of the beam range-finder model (Thrun, Burgard & Fox, Probabilistic Robotics,
            §6.3), the "standard probabilistic beam model" of paper §III-G. The default weights and the
            hit/short parameters are the ROS 1 amcl defaults (laser_z_hit 0.95, laser_z_short 0.1,
            laser_z_max 0.05, laser_z_rand 0.05, laser_sigma_hit 0.2, laser_lambda_short 0.1), with one cell
            taken as one metre. They sum to 1.15; BeamModel divides by the sum. */
        struct BeamModelParams
        {
            double zHit{0.95};
            double zShort{0.1};
            double zMax{0.05};
            double zRand{0.05};
            double sigmaHit{0.2};     ///< std dev of a true return (cells)
            double lambdaShort{0.1};  ///< rate of the short (unmapped obstacle) returns (1/cells)
            double maxRange{12.0};    ///< z_max (cells)
            double maxWidth{1.0};     ///< width w of the max-range bin [z_max - w, z_max] (one cell)
        };

        /** \brief The four-component mixture p(z | z*) = w_hit p_hit + w_short p_short + w_max p_max +
            w_rand p_rand with normalised weights: hit is N(z*, sigma_hit^2) truncated to [0, z_max], short is
            an exponential truncated to [0, z*], max a point mass at z_max (in the density: 1/w on
            [z_max - w, z_max]) and rand uniform on [0, z_max). */
        class BeamModel
        {
        public:
            /** \brief Validates \e params (InputError naming the field) and normalises the weights. */
            explicit BeamModel(const BeamModelParams &params);

            const BeamModelParams &params() const
            {
                return params_;
            }
            double weightHit() const
            {
                return wHit_;
            }
            double weightShort() const
            {
                return wShort_;
            }
            double weightMax() const
            {
                return wMax_;
            }
            double weightRand() const
            {
                return wRand_;
            }

            /** \brief p(z | z*) for an expected range 0 < z* <= z_max (z* = 0 drops the short component). */
            double density(double z, double zStar) const;
            /** \brief The four component densities, unweighted. */
            double hitDensity(double z, double zStar) const;
            double shortDensity(double z, double zStar) const;
            double maxDensity(double z) const;
            double randDensity(double z) const;

            /** \brief A simulated reading for expected range \e zStar: picks a component by weight, then draws
                from it. A max-range reading is exactly z_max (no return). */
            double sample(double zStar, std::mt19937_64 &rng) const;

        private:
            BeamModelParams params_;
            double wHit_{0.0};
            double wShort_{0.0};
            double wMax_{0.0};
            double wRand_{0.0};
        };
    }  // namespace estimation
}  // namespace fleet

#endif
