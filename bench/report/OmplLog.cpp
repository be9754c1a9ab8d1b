#include "bench/report/OmplLog.h"

#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"

namespace fleet
{
    namespace
    {
        /** Line-by-line reader of one log with file:line errors. */
        class LogReader
        {
        public:
            explicit LogReader(const std::string &path) : path_(path), in_(readInputFile(path, "benchmark log"))
            {
            }

            std::string next()
            {
                if (!std::getline(in_, line_))
                    fail("the log ends early");
                ++number_;
                return line_;
            }

            /** "<n> suffix" -> n */
            int count(const std::string &suffix)
            {
                const std::string n = number(suffix);
                if (n.find_first_not_of("0123456789") != std::string::npos || n.size() > 9)
                    fail("expected '<n>" + suffix + "', got '" + line_ + "'");
                return std::stoi(n);
            }

            /** "<number> suffix" -> number, as written (digits, at most one '.', an exponent) */
            std::string number(const std::string &suffix)
            {
                const std::string l = next();
                const auto space = l.find(' ');
                if (space == std::string::npos || space == 0 || l.substr(space) != suffix || space > 24 ||
                    l.find_first_not_of("0123456789.e+-") < space)
                    fail("expected '<n>" + suffix + "', got '" + l + "'");
                return l.substr(0, space);
            }

            int line() const
            {
                return number_;
            }

            [[noreturn]] void fail(const std::string &what) const
            {
                throw InputError(path_ + ":" + std::to_string(number_), what);
            }

        private:
            std::string path_;
            std::istringstream in_;
            std::string line_;
            int number_{0};
        };

        /** "v1; v2; ...; " -> {v1, v2, ...} */
        std::vector<std::string> splitRunLine(std::string rest, const std::string &separator)
        {
            std::vector<std::string> values;
            for (auto pos = rest.find(separator); pos != std::string::npos; pos = rest.find(separator))
            {
                values.push_back(rest.substr(0, pos));
                rest.erase(0, pos + separator.size());
            }
            return values;
        }
    }  // namespace

    void OmplLog::fail(int line, const std::string &what) const
    {
        throw InputError(path + ":" + std::to_string(line), what);
    }

    OmplLog readOmplLog(const std::string &path)
    {
        OmplLog log;
        log.path = path;
        LogReader reader(path);
        const std::string versionLine = reader.next();
        if (versionLine.rfind("fleet version ", 0) != 0)
            reader.fail("not a fleet benchmark log (line 1 is not 'fleet version X')");
        log.version = versionLine.substr(14);
        const std::string experiment = reader.next();
        if (experiment.rfind("Experiment ", 0) != 0)
            reader.fail("expected 'Experiment NAME'");
        log.experiment = experiment.substr(11);
        log.experimentLine = reader.line();
        for (int i = reader.count(" experiment properties"); i > 0; --i)
        {
            const std::string line = reader.next();
            const auto eq = line.find(" = ");
            if (eq == std::string::npos)
                reader.fail("expected 'name TYPE = value', got '" + line + "'");
            log.properties[line.substr(0, eq)] = line.substr(eq + 3);
            log.propertyLines[line.substr(0, eq)] = reader.line();
        }
        reader.next();  // Running on
        reader.next();  // Starting at
        for (int block = 0; block < 2; ++block)
        {
            if (reader.next() != "<<<|")
                reader.fail("expected '<<<|'");
            while (reader.next().find("|>>>") == std::string::npos)
            {
            }
        }
        reader.number(" is the random seed");
        log.timeLimit = reader.number(" seconds per run");
        reader.number(" MB per run");
        log.runCount = reader.number(" runs per planner");
        reader.number(" seconds spent to collect the data");
        for (int i = reader.count(" enum type"); i > 0; --i)
            reader.next();
        for (int p = reader.count(" planners"); p > 0; --p)
        {
            OmplLogPlanner planner;
            planner.name = reader.next();
            for (int i = reader.count(" common properties"); i > 0; --i)
                reader.next();
            std::vector<std::string> keys;
            for (int i = reader.count(" properties for each run"); i > 0; --i)
                keys.push_back(reader.next());
            for (int i = reader.count(" runs"); i > 0; --i)
            {
                const std::vector<std::string> values = splitRunLine(reader.next(), "; ");
                if (values.size() != keys.size())
                    reader.fail("a run line with " + std::to_string(values.size()) + " values for " +
                                std::to_string(keys.size()) + " properties");
                std::map<std::string, std::string> run;
                for (std::size_t k = 0; k < keys.size(); ++k)
                    run[keys[k]] = values[k];
                planner.runs.push_back(std::move(run));
                planner.runLines.push_back(reader.line());
            }
            std::string line = reader.next();
            if (line != ".")
            {
                // Progress properties: their names, then one line of time points per run.
                std::istringstream first(line);
                int names = 0;
                std::string suffix;
                if (!(first >> names) || !std::getline(first, suffix) || suffix != " progress properties for each run")
                    reader.fail("expected '.' or '<n> progress properties for each run' after the runs of " +
                                planner.name);
                for (int i = names; i > 0; --i)
                    reader.next();
                for (int i = reader.count(" runs"); i > 0; --i)
                    reader.next();
                if (reader.next() != ".")
                    reader.fail("expected '.' after the progress properties of " + planner.name);
            }
            log.planners.push_back(std::move(planner));
        }
        return log;
    }
}  // namespace fleet
