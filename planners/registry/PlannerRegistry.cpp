/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/registry/PlannerRegistry.h"

#include "core/Error.h"

// Generated from the FLEET_REGISTER_PLANNER uses under planners/ (planners/CMakeLists.txt): references every
// registering object file of the static library so that the linker keeps its static initialiser.
extern "C" void fleet_link_builtin_planners();

namespace fleet
{
    namespace planners
    {
        PlannerRegistry &PlannerRegistry::instance()
        {
            static PlannerRegistry registry;
            fleet_link_builtin_planners();
            return registry;
        }

        bool PlannerRegistry::add(PlannerInfo info)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (info.name.empty() || !info.factory || entries_.count(info.name) != 0)
                return false;
            const std::string name = info.name;
            entries_.emplace(name, std::move(info));
            return true;
        }

        bool PlannerRegistry::contains(const std::string &name) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return entries_.count(name) != 0;
        }

        PlannerInfo PlannerRegistry::info(const std::string &name) const
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                const auto it = entries_.find(name);
                if (it != entries_.end())
                    return it->second;
            }
            throw InputError("--planner", "unknown planner '" + name + "' (known: " + knownPlannerNames() + ")");
        }

        ob::PlannerPtr PlannerRegistry::create(const std::string &name, const ob::SpaceInformationPtr &si) const
        {
            return info(name).factory(si);
        }

        std::vector<std::string> PlannerRegistry::names() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::vector<std::string> out;
            for (const auto &entry : entries_)
                out.push_back(entry.first);
            return out;
        }

        std::string knownPlannerNames()
        {
            std::string out;
            for (const auto &name : PlannerRegistry::instance().names())
                out += (out.empty() ? "" : ", ") + name;
            return out.empty() ? "none" : out;
        }
    }  // namespace planners
}  // namespace fleet
