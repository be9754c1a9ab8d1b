// `fleet-mapf`: the `fleet mapf` command (bench/commands/MapfCommand.cpp) as an executable of its own, linked with
// only what MAPF needs (OMPL and fleet's planners, no FCL, cairo or allocators), so that it starts in less time.
// Same options, outputs and exit codes as `fleet mapf`.
#include <string>
#include <vector>

#include "bench/cli/Command.h"

int main(int argc, char **argv)
{
    fleet::cli::prepareProcess();
    return fleet::cli::runCommand("fleet-mapf", fleet::cli::commands().at("mapf"),
                                  std::vector<std::string>(argv + 1, argv + argc));
}
