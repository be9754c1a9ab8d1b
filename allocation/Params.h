#ifndef FLEET_ALLOCATION_PARAMS_
#define FLEET_ALLOCATION_PARAMS_

#include <functional>
#include <map>
#include <string>

namespace fleet
{
    namespace allocation
    {
        /** \brief Named tunables of an allocator, declared by the allocator itself in the manner of OMPL's
            ompl::base::ParamSet::declareParam, and set by name from the command line (--param name=value). */
        class Params
        {
        public:
            /** \brief Declares \e name with a setter and a getter over doubles (integers and flags are declared
                as doubles and converted by the setter). */
            void declareParam(const std::string &name, std::function<void(double)> setter,
                              std::function<double()> getter, const std::string &doc);
            /** \brief Sets \e name from text; throws InputError("--param", ...) on an unknown name or bad value. */
            void set(const std::string &name, const std::string &value);
            /** \brief Parses "name=value" and sets it. */
            void setAssignment(const std::string &assignment);
            /** \brief Current values by name. */
            std::map<std::string, double> values() const;
            /** \brief Documentation by name. */
            std::map<std::string, std::string> docs() const;

        private:
            struct Entry
            {
                std::function<void(double)> setter;
                std::function<double()> getter;
                std::string doc;
            };
            std::map<std::string, Entry> entries_;
        };
    }  // namespace allocation
}  // namespace fleet

#endif
