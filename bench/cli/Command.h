#ifndef FLEET_BENCH_CLI_COMMAND_
#define FLEET_BENCH_CLI_COMMAND_

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fleet
{
    namespace cli
    {
        /** \brief A sub-command's entry point: its arguments without the program and sub-command names.
            Returns the process exit code. InputError escapes to main, which prints it and exits with 2. */
        using CommandFunction = std::function<int(const std::vector<std::string> &args)>;

        struct Command
        {
            std::string name;
            std::string summary;
            CommandFunction run;
        };

        /** \brief Adds a sub-command to the table `fleet` dispatches on; returns true (for static registration). */
        bool registerCommand(Command command);
        /** \brief Every registered sub-command, by name. */
        const std::map<std::string, Command> &commands();

        /** \brief What every entry point does before a command runs: a write past the file-size limit fails
            with EFBIG, which the checked writers report (exit 2), instead of killing the process half-way through
            a file; OMPL, which prints its informational messages on stdout where they would mix with results
            (`--json -`), prints only warnings and errors, on stderr, unless a command asks for more. */
        void prepareProcess();

        /** \brief Runs \e command with \e args and returns its exit code: InputError is printed as
            "PROGRAM: message" on stderr with exit code 2, any other exception as "PROGRAM: internal error: ..."
            with exit code 1. */
        int runCommand(const std::string &program, const Command &command, const std::vector<std::string> &args);

    }  // namespace cli
}  // namespace fleet

/** \brief Registers a sub-command at static-initialisation time from the file that defines it. */
#define FLEET_REGISTER_COMMAND(ident, name, summary, function) \
    static const bool fleet_command_##ident = ::fleet::cli::registerCommand({name, summary, function})

#endif
