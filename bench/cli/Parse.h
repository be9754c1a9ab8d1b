#ifndef FLEET_BENCH_CLI_PARSE_
#define FLEET_BENCH_CLI_PARSE_

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace fleet
{
    namespace cli
    {
        /** \brief Runs \e app on \e args. Returns -1 to go on; 0 after printing --help; throws InputError (exit
            code 2) on an unknown option or a bad value, with CLI11's message naming the option. */
        int parse(CLI::App &app, const std::vector<std::string> &args);

        /** \brief Most episodes one campaign accepts (`bench --episodes`): a million runs of the smallest
            scenario are days of CPU, and the per-episode records of a campaign stay in the megabytes. */
        constexpr int kMaxEpisodes = 1000000;
    }  // namespace cli
}  // namespace fleet

#endif
