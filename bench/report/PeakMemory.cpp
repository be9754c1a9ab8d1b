#include "bench/report/PeakMemory.h"

#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>

namespace fleet
{
    bool PeakMemory::reset()
    {
        std::ofstream clear("/proc/self/clear_refs");
        clear << "5";
        clear.close();
        reset_ = static_cast<bool>(clear);
        return reset_;
    }

    double PeakMemory::peakMb() const
    {
        std::ifstream status("/proc/self/status");
        std::string line;
        while (std::getline(status, line))
            if (line.rfind("VmHWM:", 0) == 0)
            {
                std::istringstream fields(line.substr(6));
                double kb = 0;
                if (fields >> kb)
                    return kb / 1024.0;
            }
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
    }
}  // namespace fleet
