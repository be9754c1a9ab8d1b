// The `fleet` command: dispatches to the sub-commands registered in bench/commands/.
#include <iostream>
#include <string>
#include <vector>

#include "bench/cli/Command.h"
#include "bench/cli/PngImage.h"
#include "core/Error.h"
#include "fleet/Version.h"

namespace
{
    void usage(std::ostream &out)
    {
        out << "fleet " << FLEET_VERSION << " - warehouse fleet allocation, planning and simulation\n\n"
            << "usage: fleet <command> [options]   (fleet <command> --help for its options)\n\ncommands:\n";
        for (const auto &entry : fleet::cli::commands())
            out << "  " << entry.first << std::string(entry.first.size() < 14 ? 14 - entry.first.size() : 1, ' ')
                << entry.second.summary << '\n';
    }
}  // namespace

int main(int argc, char **argv)
{
    fleet::cli::prepareProcess();
    fleet::setPngDecoder(fleet::cli::decodePngWithCairo);  // ROS map images in PNG
    if (argc < 2)
    {
        usage(std::cerr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help")
    {
        usage(std::cout);
        return 0;
    }
    if (name == "--version")
    {
        std::cout << "fleet " << FLEET_VERSION_FULL << '\n';
        return 0;
    }
    const auto &table = fleet::cli::commands();
    const auto it = table.find(name);
    if (it == table.end())
    {
        std::cerr << "fleet: unknown command '" << fleet::oneLine(name) << "' (fleet --help lists them)\n";
        return 2;
    }
    return fleet::cli::runCommand("fleet " + name, it->second, std::vector<std::string>(argv + 2, argv + argc));
}
