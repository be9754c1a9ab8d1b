#ifndef FLEET_BENCH_CLI_PNGIMAGE_
#define FLEET_BENCH_CLI_PNGIMAGE_

#include <string>

#include "core/io/MapIO.h"

namespace fleet
{
    namespace cli
    {
        /** \brief The PNG decoder of ROS map images (setPngDecoder()), through cairo's
            cairo_image_surface_create_from_png_stream: 8-bit grey, grey with alpha, RGB or RGBA. A colour pixel's
            grey level is the mean of its red, green and blue; alpha is undone from cairo's premultiplied colours.
            Throws InputError naming \e name when cairo cannot decode the bytes. */
        GreyImage decodePngWithCairo(const std::string &bytes, const std::string &name);
    }  // namespace cli
}  // namespace fleet

#endif
