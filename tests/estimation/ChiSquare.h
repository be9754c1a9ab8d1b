#ifndef FLEET_TESTS_ESTIMATION_CHISQUARE_
#define FLEET_TESTS_ESTIMATION_CHISQUARE_

#include <cmath>

namespace fleet
{
    namespace test
    {
        /** \brief Quantile of chi^2(dof) at the standard normal quantile \e z, by the Wilson-Hilferty cube
            approximation (within about 0.1 % of the tables for dof >= 30). */
        inline double chiSquareQuantile(double dof, double z)
        {
            const double a = 2.0 / (9.0 * dof);
            const double c = 1.0 - a + z * std::sqrt(a);
            return dof * c * c * c;
        }
    }  // namespace test
}  // namespace fleet

#endif
