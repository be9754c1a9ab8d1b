#include "allocation/Params.h"

#include <cmath>
#include <cstdlib>

#include "core/Error.h"

namespace fleet
{
    namespace allocation
    {
        void Params::declareParam(const std::string &name, std::function<void(double)> setter,
                                  std::function<double()> getter, const std::string &doc)
        {
            entries_[name] = {std::move(setter), std::move(getter), doc};
        }

        void Params::set(const std::string &name, const std::string &value)
        {
            const auto it = entries_.find(name);
            if (it == entries_.end())
            {
                std::string known;
                for (const auto &e : entries_)
                    known += (known.empty() ? "" : ", ") + e.first;
                throw InputError("--param", "unknown parameter '" + name + "' (known: " + known + ")");
            }
            char *end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (value.empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
                throw InputError("--param", "parameter '" + name + "' needs a number, got '" + value + "'");
            it->second.setter(v);
        }

        void Params::setAssignment(const std::string &assignment)
        {
            const auto eq = assignment.find('=');
            if (eq == std::string::npos)
                throw InputError("--param", "expected name=value, got '" + assignment + "'");
            set(assignment.substr(0, eq), assignment.substr(eq + 1));
        }

        std::map<std::string, double> Params::values() const
        {
            std::map<std::string, double> out;
            for (const auto &e : entries_)
                out[e.first] = e.second.getter();
            return out;
        }

        std::map<std::string, std::string> Params::docs() const
        {
            std::map<std::string, std::string> out;
            for (const auto &e : entries_)
                out[e.first] = e.second.doc;
            return out;
        }
    }  // namespace allocation
}  // namespace fleet
