#ifndef FLEET_ALLOCATION_POLICIES_POLICY_
#define FLEET_ALLOCATION_POLICIES_POLICY_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Coordinator.h"

namespace fleet
{
    /** \brief Choices a user makes for a policy on the command line. */
    struct PolicyOptions
    {
        std::string planner;  ///< MAPF planner for the coordinated policies (empty: the policy's default)
    };

    struct PolicyInfo
    {
        std::string name;
        std::string summary;
        std::function<std::unique_ptr<Coordinator>(const World &, const PolicyOptions &)> make;
    };

    /** \brief Every built-in policy, in a fixed order. */
    const std::vector<PolicyInfo> &policies();
    /** \brief The policy called \e name; throws InputError (listing the known ones) for an unknown name. */
    std::unique_ptr<Coordinator> makePolicy(const std::string &name, const World &world,
                                            const PolicyOptions &options = {});
    /** \brief "greedy, scoba-cbs, ..." */
    std::string policyNames();
}  // namespace fleet

#endif
