#include "bench/cli/Command.h"

#include <stdexcept>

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
    }  // namespace cli
}  // namespace fleet
