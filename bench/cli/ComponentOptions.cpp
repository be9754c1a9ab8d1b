#include "bench/cli/ComponentOptions.h"

#include "allocation/AllocatorRegistry.h"
#include "core/Error.h"
#include "planners/registry/PlannerSpec.h"

namespace fleet
{
    namespace cli
    {
        void PolicyComponentOptions::add(CLI::App &app)
        {
            app.add_option("--allocator", allocator,
                           "allocator of a coordinated policy, NAME or NAME:key=value,... (registered: " +
                               allocation::AllocatorRegistry::instance().knownNames() + ")");
            app.add_option("--planner", planner,
                           "joint planner of a coordinated policy, NAME or NAME:key=value,... (registered: " +
                               planners::knownPlannerNames(planners::PlannerSpace::Joint) + ")");
        }

        PolicyOptions PolicyComponentOptions::parse() const
        {
            PolicyOptions options;
            if (!allocator.empty())
                options.allocator = parseComponentSpec(allocator, "--allocator");
            if (!planner.empty())
                options.planner = parseComponentSpec(planner, "--planner");
            return options;
        }

        std::vector<ComponentSpec> parseComponentSpecs(const std::vector<std::string> &items, const std::string &field)
        {
            std::vector<ComponentSpec> specs;
            for (const std::string &item : items)
                specs.push_back(parseComponentSpec(item, field));
            return specs;
        }
    }  // namespace cli
}  // namespace fleet
