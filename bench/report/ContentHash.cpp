#include "bench/report/ContentHash.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/Error.h"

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
        std::ifstream in(path, std::ios::binary);
        std::ostringstream bytes;
        if (in)
            bytes << in.rdbuf();  // an empty file leaves \e bytes empty (and its failbit set), which is fine
        if (!in.is_open() || in.bad())
            throw InputError(where, "cannot read '" + path + "' to record its content hash");
        return contentHash(bytes.str());
    }
}  // namespace fleet
