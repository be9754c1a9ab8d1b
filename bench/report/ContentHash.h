#ifndef FLEET_BENCH_REPORT_CONTENTHASH_
#define FLEET_BENCH_REPORT_CONTENTHASH_

#include <cstdint>
#include <string>

namespace fleet
{
    /** \brief 64-bit FNV-1a of \e bytes (Fowler, Noll and Vo; offset basis 14695981039346656037, prime
        1099511628211): a fingerprint of a file's content for benchmark logs, not a cryptographic hash. */
    std::uint64_t fnv1a64(const std::string &bytes);

    /** \brief "fnv1a64:" and the 16 lower-case hex digits of fnv1a64(\e bytes). */
    std::string contentHash(const std::string &bytes);

    /** \brief contentHash() of the bytes of the file \e path; throws InputError naming \e where (the option or
        field that gave the path) when the file cannot be read. */
    std::string fileContentHash(const std::string &path, const std::string &where);
}  // namespace fleet

#endif
