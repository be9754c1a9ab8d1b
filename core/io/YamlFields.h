#ifndef FLEET_CORE_IO_YAMLFIELDS_
#define FLEET_CORE_IO_YAMLFIELDS_

#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>
#include <vector>

#include "core/Error.h"

namespace fleet
{
    /** \brief Typed, range-checked access to the fields of one YAML document. Every error names the file, the
        line and the field path ("scenario.yaml:12: limits.v_max: must be > 0, got -1"). */
    class YamlFields
    {
    public:
        explicit YamlFields(std::string file) : file_(std::move(file))
        {
        }

        const std::string &file() const
        {
            return file_;
        }

        /** \brief "file:line: path" for \e node (line omitted when the node has no mark). */
        std::string where(const YAML::Node &node, const std::string &path) const;

        /** \brief Child \e key of mapping \e parent; throws when it is required and missing. */
        YAML::Node child(const YAML::Node &parent, const std::string &key, const std::string &path,
                         bool required) const;

        double number(const YAML::Node &node, const std::string &path,
                      double lo = -std::numeric_limits<double>::infinity(),
                      double hi = std::numeric_limits<double>::infinity(), bool loOpen = false) const;
        int integer(const YAML::Node &node, const std::string &path, int lo, int hi) const;
        bool boolean(const YAML::Node &node, const std::string &path) const;
        std::string string(const YAML::Node &node, const std::string &path) const;
        /** \brief A list of exactly \e n numbers (n = 0: any length). */
        std::vector<double> numbers(const YAML::Node &node, const std::string &path, std::size_t n) const;

        /** \brief Optional fields with a documented default. */
        double number(const YAML::Node &parent, const std::string &key, const std::string &path, double fallback,
                      double lo, double hi, bool loOpen = false) const;
        int integer(const YAML::Node &parent, const std::string &key, const std::string &path, int fallback,
                    int lo, int hi) const;
        bool boolean(const YAML::Node &parent, const std::string &key, const std::string &path, bool fallback) const;

        /** \brief Rejects keys of mapping \e node that are not in \e known (catches typos). */
        void onlyKeys(const YAML::Node &node, const std::string &path, const std::vector<std::string> &known) const;

    private:
        std::string file_;
    };

    /** \brief Loads a YAML file (or text, when \e isText), turning yaml-cpp errors into InputError. */
    YAML::Node loadYaml(const std::string &pathOrText, const std::string &name, bool isText = false);
}  // namespace fleet

#endif
