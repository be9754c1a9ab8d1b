#ifndef FLEET_CORE_RANDOM_
#define FLEET_CORE_RANDOM_

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace fleet
{
    /** \brief The independent random streams of one episode. Each draws from its own generator, so that
        changing how often one component draws (a new sensor, a different policy) leaves the others alone. */
    enum class RandomStream : std::uint64_t
    {
        Tasks = 1,      ///< task locations, windows, utilities
        Starts = 2,     ///< robot start cells and headings
        Actuation = 3,  ///< noise on the executed (v, omega)
        Sensors = 4,    ///< GPS fixes and LiDAR returns
        Outcomes = 5,   ///< success draws of completed services
        Policy = 6,     ///< anything a policy randomises (exploration)
        Map = 7         ///< the warehouse generator
    };

    /** \brief SplitMix64 finaliser: a bijective mix of 64 bits. */
    inline std::uint64_t mix64(std::uint64_t z)
    {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    /** \brief The generator of stream \e stream for episode seed \e seed. Same (seed, stream), same draws. */
    inline std::mt19937_64 makeRng(std::uint64_t seed, RandomStream stream)
    {
        return std::mt19937_64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(stream)));
    }

    /** \brief Uniform double in [lo, hi] from the generator's raw output. Written out rather than
        std::uniform_real_distribution so that results do not depend on the standard library's algorithm. */
    inline double uniform(std::mt19937_64 &rng, double lo, double hi)
    {
        const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
        return lo + (hi - lo) * u;
    }

    /** \brief Uniform integer in [lo, hi] (inclusive), by rejection: no modulo bias, library-independent. */
    inline int uniformInt(std::mt19937_64 &rng, int lo, int hi)
    {
        const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
        std::uint64_t r;
        do
            r = rng();
        while (r >= limit);
        return lo + static_cast<int>(r % span);
    }

    /** \brief Fisher-Yates shuffle of \e v by uniformInt() draws (library-independent, unlike std::shuffle). */
    template <typename T>
    void shuffle(std::vector<T> &v, std::mt19937_64 &rng)
    {
        for (std::size_t i = v.size(); i > 1; --i)
            std::swap(v[i - 1], v[static_cast<std::size_t>(uniformInt(rng, 0, static_cast<int>(i) - 1))]);
    }

    /** \brief Standard normal by Box-Muller from uniform() draws (library-independent, two draws per call). */
    inline double gaussian(std::mt19937_64 &rng, double sigma)
    {
        double u1 = uniform(rng, 0.0, 1.0);
        const double u2 = uniform(rng, 0.0, 1.0);
        if (u1 < 1e-300)
            u1 = 1e-300;
        return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
}  // namespace fleet

#endif
