#include "bench/cli/PngImage.h"

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>

#include "core/Error.h"

namespace fleet
{
    namespace cli
    {
        namespace
        {
            /** cairo pulls the PNG's bytes from here. */
            struct PngSource
            {
                const std::string *bytes;
                std::size_t pos{0};
            };

            cairo_status_t readPngBytes(void *closure, unsigned char *data, unsigned int length)
            {
                auto *src = static_cast<PngSource *>(closure);
                if (src->bytes->size() - src->pos < length)
                    return CAIRO_STATUS_READ_ERROR;
                std::memcpy(data, src->bytes->data() + src->pos, length);
                src->pos += length;
                return CAIRO_STATUS_SUCCESS;
            }
        }  // namespace

        GreyImage decodePngWithCairo(const std::string &bytes, const std::string &name)
        {
            PngSource src{&bytes};
            const std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t *)> surface(
                cairo_image_surface_create_from_png_stream(readPngBytes, &src), cairo_surface_destroy);
            if (const cairo_status_t status = cairo_surface_status(surface.get()); status != CAIRO_STATUS_SUCCESS)
                throw InputError(name, std::string("cannot decode PNG image: ") + cairo_status_to_string(status));
            const cairo_format_t format = cairo_image_surface_get_format(surface.get());
            if (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24)
                throw InputError(name,
                                 "PNG image: unsupported pixel format (8-bit grey, grey-alpha, RGB or RGBA only)");
            GreyImage image;
            image.width = cairo_image_surface_get_width(surface.get());
            image.height = cairo_image_surface_get_height(surface.get());
            cairo_surface_flush(surface.get());
            const unsigned char *data = cairo_image_surface_get_data(surface.get());
            const int stride = cairo_image_surface_get_stride(surface.get());
            const auto count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
            image.grey.resize(count);
            image.alpha.resize(count);
            for (int y = 0; y < image.height; ++y)
            {
                const auto *row =
                    reinterpret_cast<const std::uint32_t *>(data + static_cast<std::ptrdiff_t>(y) * stride);
                for (int x = 0; x < image.width; ++x)
                {
                    // Native-endian 0xAARRGGBB, colour premultiplied by alpha (RGB24: alpha byte unused, opaque).
                    const std::uint32_t px = row[x];
                    const unsigned a = format == CAIRO_FORMAT_ARGB32 ? (px >> 24) & 0xffu : 255u;
                    const double sum = ((px >> 16) & 0xffu) + ((px >> 8) & 0xffu) + (px & 0xffu);
                    const double grey = a == 0 ? 0.0 : sum / 3.0 * 255.0 / a;
                    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                          static_cast<std::size_t>(x);
                    image.grey[i] = static_cast<std::uint8_t>(std::min(255.0, grey + 0.5));
                    image.alpha[i] = static_cast<std::uint8_t>(a);
                }
            }
            return image;
        }
    }  // namespace cli
}  // namespace fleet
