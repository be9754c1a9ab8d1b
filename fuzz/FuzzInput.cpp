#include "fuzz/FuzzInput.h"

#include <unistd.h>

#include <fstream>

namespace fleet
{
    namespace fuzz
    {
        std::string scratchFolder()
        {
            static const std::string folder = []
            {
                const char *tmp = std::getenv("TMPDIR");
                std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/fleet-fuzz-XXXXXX";
                if (!::mkdtemp(pattern.data()))
                {
                    std::perror("fuzz: mkdtemp");
                    std::abort();
                }
                return pattern;
            }();
            return folder;
        }

        std::string writeScratch(const std::string &name, const std::string &bytes)
        {
            const std::string path = scratchFolder() + "/" + name;
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << bytes;
            out.close();
            if (!out)
            {
                std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
                std::abort();
            }
            return path;
        }
    }  // namespace fuzz
}  // namespace fleet
