#include "core/io/YamlFields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fleet
{
    namespace
    {
        std::string show(const YAML::Node &node)
        {
            if (node.IsScalar())
                return "'" + node.Scalar() + "'";
            if (node.IsSequence())
                return "a list";
            if (node.IsMap())
                return "a mapping";
            return "nothing";
        }

        std::string fmt(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }
    }  // namespace

    std::string YamlFields::where(const YAML::Node &node, const std::string &path) const
    {
        const int line = node.Mark().line;
        return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) + ": " + path;
    }

    YAML::Node YamlFields::child(const YAML::Node &parent, const std::string &key, const std::string &path,
                                 bool required) const
    {
        if (parent && !parent.IsMap())
            throw InputError(where(parent, path.substr(0, path.rfind('.') == std::string::npos ? 0 : path.rfind('.'))),
                             "expected a mapping, got " + show(parent));
        const YAML::Node n = parent ? parent[key] : YAML::Node();
        if (required && (!n || n.IsNull()))
            throw InputError(where(parent, path), "missing required field");
        return n;
    }

    double YamlFields::number(const YAML::Node &node, const std::string &path, double lo, double hi,
                              bool loOpen) const
    {
        double v = 0.0;
        if (!node.IsScalar())
            throw InputError(where(node, path), "must be a number, got " + show(node));
        try
        {
            v = node.as<double>();
        }
        catch (const YAML::Exception &)
        {
            throw InputError(where(node, path), "must be a number, got " + show(node));
        }
        if (!std::isfinite(v))
            throw InputError(where(node, path), "must be finite");
        if ((loOpen ? v <= lo : v < lo) || v > hi)
        {
            std::string range = std::isinf(hi) ? std::string(loOpen ? "> " : ">= ") + fmt(lo)
                                : std::isinf(lo) ? "<= " + fmt(hi)
                                                 : "in " + std::string(loOpen ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]";
            throw InputError(where(node, path), "must be " + range + ", got " + fmt(v));
        }
        return v;
    }

    int YamlFields::integer(const YAML::Node &node, const std::string &path, int lo, int hi) const
    {
        long long v = 0;
        if (!node.IsScalar())
            throw InputError(where(node, path), "must be an integer, got " + show(node));
        try
        {
            v = node.as<long long>();
        }
        catch (const YAML::Exception &)
        {
            throw InputError(where(node, path), "must be an integer, got " + show(node));
        }
        if (v < lo || v > hi)
            throw InputError(where(node, path),
                             "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
        return static_cast<int>(v);
    }

    bool YamlFields::boolean(const YAML::Node &node, const std::string &path) const
    {
        try
        {
            if (node.IsScalar())
                return node.as<bool>();
        }
        catch (const YAML::Exception &)
        {
        }
        throw InputError(where(node, path), "must be true or false, got " + show(node));
    }

    std::string YamlFields::string(const YAML::Node &node, const std::string &path) const
    {
        if (!node.IsScalar())
            throw InputError(where(node, path), "must be a string, got " + show(node));
        return node.Scalar();
    }

    std::vector<double> YamlFields::numbers(const YAML::Node &node, const std::string &path, std::size_t n) const
    {
        if (!node.IsSequence() || (n != 0 && node.size() != n))
            throw InputError(where(node, path), n ? "must be a list of " + std::to_string(n) + " numbers"
                                                  : std::string("must be a list of numbers"));
        std::vector<double> out;
        for (std::size_t i = 0; i < node.size(); ++i)
            out.push_back(number(node[i], path + "[" + std::to_string(i) + "]"));
        return out;
    }

    double YamlFields::number(const YAML::Node &parent, const std::string &key, const std::string &path,
                              double fallback, double lo, double hi, bool loOpen) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n ? number(n, path, lo, hi, loOpen) : fallback;
    }

    int YamlFields::integer(const YAML::Node &parent, const std::string &key, const std::string &path, int fallback,
                            int lo, int hi) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n ? integer(n, path, lo, hi) : fallback;
    }

    bool YamlFields::boolean(const YAML::Node &parent, const std::string &key, const std::string &path,
                             bool fallback) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n ? boolean(n, path) : fallback;
    }

    void YamlFields::onlyKeys(const YAML::Node &node, const std::string &path,
                              const std::vector<std::string> &known) const
    {
        if (!node)
            return;
        if (!node.IsMap())
            throw InputError(where(node, path), "expected a mapping, got " + show(node));
        for (const auto &kv : node)
        {
            const std::string key = kv.first.Scalar();
            if (std::find(known.begin(), known.end(), key) == known.end())
            {
                std::string list;
                for (const auto &k : known)
                    list += (list.empty() ? "" : ", ") + k;
                throw InputError(where(kv.first, path.empty() ? key : path + "." + key),
                                 "unknown field (known: " + list + ")");
            }
        }
    }

    YAML::Node loadYaml(const std::string &pathOrText, const std::string &name, bool isText)
    {
        try
        {
            return isText ? YAML::Load(pathOrText) : YAML::LoadFile(pathOrText);
        }
        catch (const YAML::BadFile &)
        {
            throw InputError(name, "cannot open file");
        }
        catch (const YAML::Exception &e)
        {
            throw InputError(name + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
        }
    }
}  // namespace fleet
