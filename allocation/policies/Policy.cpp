#include "allocation/policies/Policy.h"

#include "allocation/policies/GreedyPolicy.h"
#include "core/Error.h"

namespace fleet
{
    const std::vector<PolicyInfo> &policies()
    {
        static const std::vector<PolicyInfo> table = {
            {"greedy", "greedy A* baseline: every free robot heads for its nearest unclaimed task (§IV-B.1)",
             [](const World &, const PolicyOptions &) { return std::make_unique<GreedyPolicy>(); }},
        };
        return table;
    }

    std::string policyNames()
    {
        std::string names;
        for (const auto &p : policies())
            names += (names.empty() ? "" : ", ") + p.name;
        return names;
    }

    std::unique_ptr<Coordinator> makePolicy(const std::string &name, const World &world, const PolicyOptions &options)
    {
        for (const auto &p : policies())
            if (p.name == name)
                return p.make(world, options);
        throw InputError("--policy", "unknown policy '" + name + "' (known: " + policyNames() + ")");
    }
}  // namespace fleet
