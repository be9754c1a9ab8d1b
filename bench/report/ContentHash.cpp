#include "bench/report/ContentHash.h"

#include <cstdio>

#include "core/Error.h"
#include "core/io/InputFile.h"

namespace fleet
{
    std::uint64_t fnv1a64(const std::string &bytes)
    {
        std::uint64_t h = 14695981039346656037ull;
        for (const char c : bytes)
        {
            h ^= static_cast<unsigned char>(c);
            h *= 1099511628211ull;
        }
        return h;
    }

    std::string contentHash(const std::string &bytes)
    {
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
        return std::string("fnv1a64:") + hex;
    }

    std::string fileContentHash(const std::string &path, const std::string &where)
    {
        try
        {
            return contentHash(readInputFile(path, "file"));
        }
        catch (const InputError &e)
        {
            throw InputError(where, std::string("cannot record the content hash: ") + e.what());
        }
    }
}  // namespace fleet
