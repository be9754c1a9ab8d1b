#ifndef FLEET_ESTIMATION_DETAIL_DRAWS_
#define FLEET_ESTIMATION_DETAIL_DRAWS_

#include <cmath>
#include <random>

namespace fleet
{
    namespace estimation
    {
        namespace detail
        {
            /** \brief Uniform double in [0, 1) from the top 53 bits of one draw. Written out (not
                std::uniform_real_distribution) so sensor noise does not depend on the standard library. */
            inline double uniform01(std::mt19937_64 &rng)
            {
                return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
            }

            /** \brief N(0, sigma^2) by Box-Muller, two uniform draws per call (library-independent). */
            inline double gaussian(std::mt19937_64 &rng, double sigma)
            {
                double u1 = uniform01(rng);
                const double u2 = uniform01(rng);
                if (u1 < 1e-300)
                    u1 = 1e-300;
                return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
            }
        }  // namespace detail
    }  // namespace estimation
}  // namespace fleet

#endif
