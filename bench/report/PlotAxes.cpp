#include "bench/report/PlotAxes.h"

#include <cairo.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace fleet
{
    double tickStep(double range)
    {
        const double raw = range / 5.0;
        const double power = std::pow(10.0, std::floor(std::log10(raw)));
        for (double m : {1.0, 2.0, 5.0})
            if (m * power >= raw)
                return m * power;
        return 10.0 * power;
    }

    std::string tickLabel(double v, double step)
    {
        const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
        std::ostringstream s;
        s << std::fixed << std::setprecision(decimals) << (std::fabs(v) < step * 1e-9 ? 0.0 : v);
        return s.str();
    }

    void centredText(cairo_t *cr, double x, double y, const std::string &text)
    {
        cairo_text_extents_t e;
        cairo_text_extents(cr, text.c_str(), &e);
        cairo_move_to(cr, x - e.width / 2 - e.x_bearing, y);
        cairo_show_text(cr, text.c_str());
    }
}  // namespace fleet
