#include "core/io/YamlFields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/io/InputFile.h"

namespace fleet
{
    namespace
    {
        std::string fmt(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }

        std::string listOf(const std::vector<std::string> &names)
        {
            std::string list;
            for (const auto &k : names)
                list += (list.empty() ? "" : ", ") + k;
            return list;
        }

        /** "in (0, 1]", "> 0", ">= 0", "<= 5" for the range check's message. */
        std::string rangeText(double lo, double hi, bool loOpen, bool hiOpen)
        {
            if (std::isinf(hi))
                return std::string(loOpen ? "> " : ">= ") + fmt(lo);
            if (std::isinf(lo))
                return std::string(hiOpen ? "< " : "<= ") + fmt(hi);
            return "in " + std::string(loOpen ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hiOpen ? ")" : "]");
        }
    }  // namespace

    std::string YamlFields::show(const YAML::Node &node)
    {
        if (!node.IsDefined() || node.IsNull())
            return "nothing";
        if (node.IsScalar())
            return "'" + node.Scalar() + "'";
        if (node.IsSequence())
            return "a list";
        return "a mapping";
    }

    std::string YamlFields::join(const std::string &path, const std::string &key)
    {
        return path.empty() ? key : path + "." + key;
    }

    std::string YamlFields::index(const std::string &path, std::size_t i)
    {
        return path + "[" + std::to_string(i) + "]";
    }

    std::string YamlFields::where(const YAML::Node &node, const std::string &path) const
    {
        const int line = node.IsDefined() ? node.Mark().line : -1;
        return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) +
               (path.empty() ? std::string() : ": " + path);
    }

    void YamlFields::fail(const YAML::Node &node, const std::string &path, const std::string &problem) const
    {
        throw InputError(where(node, path), problem);
    }

    YAML::Node YamlFields::child(const YAML::Node &parent, const std::string &key, const std::string &path,
                                 bool required) const
    {
        if (parent.IsDefined() && !parent.IsNull() && !parent.IsMap())
        {
            const auto dot = path.rfind('.');
            fail(parent, dot == std::string::npos ? std::string() : path.substr(0, dot),
                 "expected a mapping, got " + show(parent));
        }
        if (!parent.IsDefined() || !parent.IsMap())
        {
            if (required)
                fail(parent, path, "missing required field");
            return YAML::Node(YAML::NodeType::Undefined);
        }
        for (const auto &kv : parent)
            if (kv.first.IsScalar() && kv.first.Scalar() == key)
            {
                // "key:" with nothing after it: located at the key (yaml-cpp marks an empty value on the next line)
                if (kv.second.IsNull())
                    fail(kv.first, path, required ? "missing required value" : "expected a value, got nothing");
                return kv.second;
            }
        if (required)
            fail(parent, path, "missing required field");
        return YAML::Node(YAML::NodeType::Undefined);
    }

    void YamlFields::requireScalar(const YAML::Node &node, const std::string &path, const std::string &expected) const
    {
        if (!node.IsDefined())
            fail(node, path, "missing required field");
        if (!node.IsScalar())
            fail(node, path, "expected " + expected + ", got " + show(node));
    }

    double YamlFields::number(const YAML::Node &node, const std::string &path, double lo, double hi, bool loOpen,
                              bool hiOpen) const
    {
        requireScalar(node, path, "a number");
        double v = 0.0;
        try
        {
            v = node.as<double>();
        }
        catch (const YAML::Exception &)
        {
            fail(node, path, "expected a number, got " + show(node));
        }
        if (!std::isfinite(v))
            fail(node, path, "expected a finite number, got " + show(node));
        if ((loOpen ? v <= lo : v < lo) || (hiOpen ? v >= hi : v > hi))
            fail(node, path, "must be " + rangeText(lo, hi, loOpen, hiOpen) + ", got " + fmt(v));
        return v;
    }

    int YamlFields::integer(const YAML::Node &node, const std::string &path, int lo, int hi) const
    {
        requireScalar(node, path, "an integer");
        long long v = 0;
        try
        {
            v = node.as<long long>();
        }
        catch (const YAML::Exception &)
        {
            fail(node, path, "expected an integer, got " + show(node));
        }
        if (v < lo || v > hi)
            fail(node, path,
                 "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
        return static_cast<int>(v);
    }

    bool YamlFields::boolean(const YAML::Node &node, const std::string &path) const
    {
        requireScalar(node, path, "true or false");
        try
        {
            return node.as<bool>();
        }
        catch (const YAML::Exception &)
        {
            fail(node, path, "expected true or false, got " + show(node));
        }
    }

    std::string YamlFields::string(const YAML::Node &node, const std::string &path) const
    {
        requireScalar(node, path, "a string");
        return node.Scalar();
    }

    std::size_t YamlFields::choice(const YAML::Node &node, const std::string &path,
                                   const std::vector<std::string> &choices) const
    {
        requireScalar(node, path, "one of " + listOf(choices));
        const auto it = std::find(choices.begin(), choices.end(), node.Scalar());
        if (it == choices.end())
            fail(node, path, "expected one of " + listOf(choices) + ", got " + show(node));
        return static_cast<std::size_t>(it - choices.begin());
    }

    YAML::Node YamlFields::list(const YAML::Node &node, const std::string &path, bool nonEmpty) const
    {
        if (!node.IsDefined())
            fail(node, path, "missing required field");
        const std::string expected = nonEmpty ? "a non-empty list" : "a list";
        if (!node.IsSequence())
            fail(node, path, "expected " + expected + ", got " + show(node));
        if (nonEmpty && node.size() == 0)
            fail(node, path, "expected " + expected + ", got an empty list");
        return node;
    }

    void YamlFields::requireList(const YAML::Node &node, const std::string &path, std::size_t n,
                                 const std::string &what) const
    {
        const std::string expected = n ? "a list of " + std::to_string(n) + " " + what : "a list of " + what;
        if (!node.IsDefined())
            fail(node, path, "missing required field");
        if (!node.IsSequence())
            fail(node, path, "expected " + expected + ", got " + show(node));
        if (n != 0 && node.size() != n)
            fail(node, path, "expected " + expected + ", got " + std::to_string(node.size()));
    }

    std::vector<double> YamlFields::numbers(const YAML::Node &node, const std::string &path, std::size_t n, double lo,
                                            double hi, bool loOpen) const
    {
        requireList(node, path, n, "numbers");
        std::vector<double> out;
        for (std::size_t i = 0; i < node.size(); ++i)
            out.push_back(number(node[i], index(path, i), lo, hi, loOpen));
        return out;
    }

    std::vector<int> YamlFields::integers(const YAML::Node &node, const std::string &path, std::size_t n, int lo,
                                          int hi) const
    {
        requireList(node, path, n, "integers");
        std::vector<int> out;
        for (std::size_t i = 0; i < node.size(); ++i)
            out.push_back(integer(node[i], index(path, i), lo, hi));
        return out;
    }

    double YamlFields::number(const YAML::Node &parent, const std::string &key, const std::string &path,
                              double fallback, double lo, double hi, bool loOpen, bool hiOpen) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n.IsDefined() ? number(n, path, lo, hi, loOpen, hiOpen) : fallback;
    }

    int YamlFields::integer(const YAML::Node &parent, const std::string &key, const std::string &path, int fallback,
                            int lo, int hi) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n.IsDefined() ? integer(n, path, lo, hi) : fallback;
    }

    bool YamlFields::boolean(const YAML::Node &parent, const std::string &key, const std::string &path,
                             bool fallback) const
    {
        const YAML::Node n = child(parent, key, path, false);
        return n.IsDefined() ? boolean(n, path) : fallback;
    }

    void YamlFields::onlyKeys(const YAML::Node &node, const std::string &path,
                              const std::vector<std::string> &known) const
    {
        if (!node.IsDefined())
            return;
        if (!node.IsMap())
            fail(node, path, "expected a mapping, got " + show(node));
        for (const auto &kv : node)
        {
            if (!kv.first.IsScalar())
                fail(kv.first, path, "expected a field name, got " + show(kv.first));
            const std::string key = kv.first.Scalar();
            if (std::find(known.begin(), known.end(), key) == known.end())
                fail(kv.first, join(path, key), "unknown field (known: " + listOf(known) + ")");
        }
    }

    YAML::Node loadYaml(const std::string &pathOrText, const std::string &name, bool isText)
    {
        try
        {
            return YAML::Load(isText ? pathOrText : readInputFile(pathOrText, "file"));
        }
        catch (const YAML::Exception &e)
        {
            throw InputError(name + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
        }
    }
}  // namespace fleet
