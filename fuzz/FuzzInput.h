#ifndef FLEET_FUZZ_FUZZINPUT_
#define FLEET_FUZZ_FUZZINPUT_

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <string>

#include "core/Error.h"

// One fuzz target per input format: each defines LLVMFuzzerTestOneInput, run by libFuzzer (clang, -fsanitize=fuzzer)
// or by the seeded mutation driver (MutationDriver.cpp). An input must end in success or an InputError whose
// message names where the problem is; any other exception aborts, and so does a sanitizer report.
namespace fleet
{
    namespace fuzz
    {
        /** \brief The input as text. */
        inline std::string text(const std::uint8_t *data, std::size_t size)
        {
            return std::string(reinterpret_cast<const char *>(data), size);
        }

        /** \brief A private folder for the targets whose reader takes a path (created once per process). */
        std::string scratchFolder();

        /** \brief Writes \e bytes to scratchFolder()/\e name and returns its path. */
        std::string writeScratch(const std::string &name, const std::string &bytes);

        /** \brief Runs \e parse: success, or an InputError that starts with \e where (the file it reads); anything
            else aborts with the exception's message. */
        template <typename Parse>
        void expectSuccessOrInputError(const std::string &where, Parse parse)
        {
            try
            {
                parse();
            }
            catch (const InputError &e)
            {
                const std::string message = oneLine(e.what());
                if (message.empty() || message.find('\n') != std::string::npos ||
                    message.compare(0, where.size(), where) != 0)
                {
                    std::fprintf(stderr, "fuzz: InputError not located at '%s': %s\n", where.c_str(), message.c_str());
                    std::abort();
                }
            }
            catch (const std::exception &e)
            {
                std::fprintf(stderr, "fuzz: not an InputError: %s\n", oneLine(e.what()).c_str());
                std::abort();
            }
        }
    }  // namespace fuzz
}  // namespace fleet

#endif
