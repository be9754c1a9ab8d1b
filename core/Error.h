#ifndef FLEET_CORE_ERROR_
#define FLEET_CORE_ERROR_

#include <stdexcept>
#include <string>

namespace fleet
{
    /** \brief Bad input from a file, a scenario field or the command line. The message names where the
        problem is (file and line, or the field path) and what is wrong; the `fleet` command prints it on
        one line and exits with code 2. */
    class InputError : public std::runtime_error
    {
    public:
        /** \brief \e where is "file:line", "file: field" or "--option"; \e what says what is wrong. */
        InputError(const std::string &where, const std::string &what)
            : std::runtime_error(where.empty() ? what : where + ": " + what)
        {
        }
    };

    /** \brief \e message on one line: the control characters it may echo from the input (newlines, tabs, NUL,
        ...) escaped as \\n, \\t and \\xHH, every other byte kept. */
    inline std::string oneLine(const std::string &message)
    {
        static const char *hex = "0123456789abcdef";
        std::string out;
        for (const char c : message)
        {
            const auto u = static_cast<unsigned char>(c);
            if (c == '\n')
                out += "\\n";
            else if (c == '\t')
                out += "\\t";
            else if (u < 0x20 || u == 0x7f)
                out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
            else
                out += c;
        }
        return out;
    }

    /** \brief A computation that could not produce a valid result (a filter that went non-finite, a planner
        invariant violated). Reported, never propagated into metrics. */
    class RuntimeFailure : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };
}  // namespace fleet

#endif
