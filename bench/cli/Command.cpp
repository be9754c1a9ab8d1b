#include "bench/cli/Command.h"

#include <csignal>
#include <exception>
#include <iostream>
#include <stdexcept>

#include <ompl/util/Console.h>

#include "core/Error.h"

namespace fleet
{
    namespace cli
    {
        namespace
        {
            std::map<std::string, Command> &table()
            {
                static std::map<std::string, Command> t;
                return t;
            }
        }  // namespace

        bool registerCommand(Command command)
        {
            const std::string name = command.name;
            if (!table().emplace(name, std::move(command)).second)
                throw std::logic_error("fleet: sub-command '" + name + "' registered twice");
            return true;
        }

        const std::map<std::string, Command> &commands()
        {
            return table();
        }

        void prepareProcess()
        {
            std::signal(SIGXFSZ, SIG_IGN);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }

        int runCommand(const std::string &program, const Command &command, const std::vector<std::string> &args)
        {
            try
            {
                return command.run(args);
            }
            catch (const InputError &e)
            {
                std::cerr << program << ": " << oneLine(e.what()) << '\n';
                return 2;
            }
            catch (const std::exception &e)
            {
                std::cerr << program << ": internal error: " << oneLine(e.what()) << '\n';
                return 1;
            }
        }
    }  // namespace cli
}  // namespace fleet
