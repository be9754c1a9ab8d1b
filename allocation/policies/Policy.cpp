#include "allocation/policies/Policy.h"

#include "allocation/policies/CoordinatedPolicy.h"
#include "allocation/policies/GreedyPolicy.h"
#include "allocation/policies/RlPolicy.h"
#include "core/Error.h"

namespace fleet
{
    const std::vector<PolicyInfo> &policies()
    {
        static const std::vector<PolicyInfo> table = {
            {"greedy", "greedy A* baseline: every free robot heads for its nearest unclaimed task (§IV-B.1)",
             [](const World &, const PolicyOptions &) { return std::make_unique<GreedyPolicy>(); }},
            {"rl", "Q-learning dispatch baseline: a shared Q-table picks a task or waits, uncoordinated A* (§IV)",
             [](const World &w, const PolicyOptions &) { return makeRlPolicy(w); }},
            {"scoba-cbs", "SCoBA allocation -> PM-CBS on the region graph -> grid refinement -> ordered execution",
             [](const World &, const PolicyOptions &o) {
                 return std::make_unique<CoordinatedPolicy>("scoba-cbs", "scoba", o.planner.empty() ? "PMCBS" : o.planner);
             }},
            {"scoba-ratio-cbs", "the paper's variant: ratio rule (§III-B) -> PM-CBS -> refinement -> ordered execution",
             [](const World &, const PolicyOptions &o) {
                 return std::make_unique<CoordinatedPolicy>("scoba-ratio-cbs", "ratio",
                                                            o.planner.empty() ? "PMCBS" : o.planner);
             }},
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
