#ifndef FLEET_BENCH_REPORT_PLOTAXES_
#define FLEET_BENCH_REPORT_PLOTAXES_

#include <string>

typedef struct _cairo cairo_t;

namespace fleet
{
    /** \brief A round tick step (1, 2 or 5 times a power of ten) giving about five intervals over \e range. */
    double tickStep(double range);

    /** \brief \e v with as many decimals as \e step needs (0 for steps of 1 and more). */
    std::string tickLabel(double v, double step);

    /** \brief Shows \e text centred horizontally on \e x with its baseline at \e y. */
    void centredText(cairo_t *cr, double x, double y, const std::string &text);
}  // namespace fleet

#endif
