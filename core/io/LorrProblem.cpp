#include "core/io/LorrProblem.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"
#include "core/io/YamlFields.h"

namespace fleet
{
    namespace
    {
        std::string folderOf(const std::string &path)
        {
            const auto slash = path.find_last_of('/');
            return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
        }

        std::string resolve(const std::string &dir, const std::string &file)
        {
            return !file.empty() && file[0] == '/' ? file : dir + "/" + file;
        }

        /** The non-blank lines of \e in, each with its 1-based line number; '\r' and surrounding blanks removed. */
        std::vector<std::pair<int, std::string>> lines(std::istream &in)
        {
            std::vector<std::pair<int, std::string>> out;
            std::string line;
            int no = 0;
            while (std::getline(in, line))
            {
                ++no;
                const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
                if (b != std::string::npos)
                    out.emplace_back(no, line.substr(b, e - b + 1));
            }
            return out;
        }

        /** The non-negative integers of \e text separated by commas or blanks; an error for anything else. */
        std::vector<int> integersOf(const std::string &text, const std::string &where, const std::string &what)
        {
            std::vector<int> out;
            std::size_t i = 0;
            while (i < text.size())
            {
                if (text[i] == ',' || text[i] == ' ' || text[i] == '\t')
                {
                    ++i;
                    continue;
                }
                long long v = 0;
                const std::size_t start = i;
                while (i < text.size() && text[i] >= '0' && text[i] <= '9')
                {
                    v = v * 10 + (text[i] - '0');
                    if (v > INT_MAX)
                        throw InputError(where, what + " " + text.substr(start) + " is too large");
                    ++i;
                }
                if (i == start || (i < text.size() && text[i] != ',' && text[i] != ' ' && text[i] != '\t'))
                    throw InputError(where, "expected " + what + " values (non-negative integers), got '" + text + "'");
                out.push_back(static_cast<int>(v));
            }
            return out;
        }

        /** The count on the first line and the lines that follow it, checked to match. */
        std::vector<std::pair<int, std::string>> countedLines(std::istream &in, const std::string &name,
                                                              const std::string &what)
        {
            auto all = lines(in);
            if (all.empty())
                throw InputError(name, "empty file, expected the number of " + what + "s on the first line");
            const auto count = integersOf(all[0].second, name + ":" + std::to_string(all[0].first), "count");
            if (count.size() != 1)
                throw InputError(name + ":" + std::to_string(all[0].first),
                                 "expected the number of " + what + "s alone on the first line");
            all.erase(all.begin());
            if (static_cast<long long>(all.size()) != count[0])
                throw InputError(name, "the first line announces " + std::to_string(count[0]) + " " + what +
                                           "s, the file has " + std::to_string(all.size()));
            return all;
        }

        /** The file \e path through the checked opener, a problem reported at the problem's \e field too. */
        std::istringstream open(const std::string &path, const std::string &field, const std::string &what)
        {
            try
            {
                return std::istringstream(readInputFile(path, what));
            }
            catch (const InputError &e)
            {
                throw InputError(field, e.what());
            }
        }
    }  // namespace

    int LorrProblem::revealPool(int robots) const
    {
        return std::max(1, static_cast<int>(std::floor(numTasksReveal * robots)));
    }

    std::vector<int> parseLorrAgents(std::istream &in, const std::string &name)
    {
        std::vector<int> agents;
        for (const auto &[no, text] : countedLines(in, name, "agent"))
        {
            const auto v = integersOf(text, name + ":" + std::to_string(no), "cell index");
            if (v.size() != 1)
                throw InputError(name + ":" + std::to_string(no), "expected one cell index, got '" + text + "'");
            agents.push_back(v[0]);
        }
        return agents;
    }

    std::vector<std::vector<int>> parseLorrTasks(std::istream &in, const std::string &name)
    {
        std::vector<std::vector<int>> tasks;
        for (const auto &[no, text] : countedLines(in, name, "task"))
            tasks.push_back(integersOf(text, name + ":" + std::to_string(no), "cell index"));
        return tasks;
    }

    LorrProblem readLorrProblem(const std::string &path)
    {
        // JSON is read as YAML (a JSON object is a YAML flow mapping), so errors name the line like scenario files.
        const YAML::Node j = loadYaml(path, path);
        const YamlFields f(path);
        if (!j.IsMap())
            f.fail(j, "", "expected a JSON object with mapFile, agentFile, taskFile and teamSize");
        LorrProblem p;
        p.source = path;
        const std::string dir = folderOf(path);
        const auto file = [&](const char *key) { return resolve(dir, f.string(f.child(j, key, key, true), key)); };
        p.mapFile = file("mapFile");
        const std::string agentFile = file("agentFile");
        const std::string taskFile = file("taskFile");
        p.teamSize = f.integer(f.child(j, "teamSize", "teamSize", true), "teamSize", 1, 1000000);
        p.numTasksReveal = f.number(j, "numTasksReveal", "numTasksReveal", 1.0, 0.0, 1e6, true);
        {
            std::istringstream a = open(agentFile, f.where(j["agentFile"], "agentFile"), "agent file");
            p.agents = parseLorrAgents(a, agentFile);
        }
        if (static_cast<int>(p.agents.size()) < p.teamSize)
            f.fail(j["teamSize"], "teamSize",
                   std::to_string(p.teamSize) + " robots, but " + agentFile + " lists " +
                       std::to_string(p.agents.size()) + " agents");
        std::istringstream t = open(taskFile, f.where(j["taskFile"], "taskFile"), "task file");
        p.tasks = parseLorrTasks(t, taskFile);
        return p;
    }
}  // namespace fleet
