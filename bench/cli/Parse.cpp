#include "bench/cli/Parse.h"

#include <algorithm>
#include <iostream>

#include "core/Error.h"

namespace fleet
{
    namespace cli
    {
        int parse(CLI::App &app, const std::vector<std::string> &args)
        {
            std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them back to front
            try
            {
                app.parse(reversed);
            }
            catch (const CLI::CallForHelp &)
            {
                std::cout << app.help();
                return 0;
            }
            catch (const CLI::ParseError &e)
            {
                throw InputError("", e.what());
            }
            return -1;
        }
    }  // namespace cli
}  // namespace fleet
