// `fleet allocate INSTANCE.yaml --solver NAME[:key=value,...] [--json FILE|-] [--policy-tree]`: solves one
// allocation instance (docs/allocation.md) with a registered allocator and prints the plan, or writes it as JSON.
#include <fstream>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "allocation/AllocatorRegistry.h"
#include "allocation/LagrangianBound.h"
#include "allocation/io/InstanceYaml.h"
#include "bench/cli/Command.h"
#include "bench/cli/Output.h"
#include "bench/cli/ComponentOptions.h"
#include "bench/cli/Parse.h"
#include "core/Error.h"
#include "planners/registry/ParamText.h"

namespace
{
    using fleet::allocation::AllocationResult;
    using nlohmann::json;

    using fleet::allocation::AllocationProblem;

    /** A robot's / task's id as the instance gave it: a JSON number for an integer id, a string for a name. */
    json robotId(const AllocationProblem &p, int id)
    {
        const std::size_t i = static_cast<std::size_t>(p.robotIndex(id));
        return p.robotNamed(i) ? json(p.robotName(i)) : json(id);
    }
    json taskId(const AllocationProblem &p, int id)
    {
        if (id < 0)
            return json(nullptr);
        const std::size_t j = static_cast<std::size_t>(p.taskIndex(id));
        return p.taskNamed(j) ? json(p.taskName(j)) : json(id);
    }
    std::string robotText(const AllocationProblem &p, int id)
    {
        return p.robotName(static_cast<std::size_t>(p.robotIndex(id)));
    }
    std::string taskText(const AllocationProblem &p, int id)
    {
        return p.taskName(static_cast<std::size_t>(p.taskIndex(id)));
    }

    json treeJson(const AllocationProblem &p, const fleet::allocation::PolicyTree &tree)
    {
        json nodes = json::array();
        for (const auto &n : tree.nodes)
        {
            json branches = json::array();
            for (const auto &b : n.branches)
                branches.push_back({{"probability", b.probability},
                                    {"arrival", b.arrival},
                                    {"start", b.start},
                                    {"free_at", b.freeAt},
                                    {"on_time", b.onTime},
                                    {"success", b.success},
                                    {"next", b.next}});
            json node = {{"time", n.time}, {"value", n.value}, {"branches", branches}};
            node["task"] = taskId(p, n.task);
            nodes.push_back(node);
        }
        return {
            {"robot", robotId(p, tree.robot)}, {"value", tree.value}, {"truncated", tree.truncated}, {"nodes", nodes}};
    }

    /** The allocator's parameters with their current values, numbers as JSON numbers. */
    json paramsJson(const ompl::base::ParamSet &params)
    {
        std::map<std::string, std::string> values;
        params.getParams(values);
        json out = json::object();
        for (const auto &kv : values)
        {
            char *end = nullptr;
            const double number = std::strtod(kv.second.c_str(), &end);
            if (!kv.second.empty() && end != nullptr && *end == '\0')
                out[kv.first] = number;
            else
                out[kv.first] = kv.second;
        }
        return out;
    }

    json resultJson(const AllocationProblem &p, const AllocationResult &r, const std::string &instance,
                    const json &params)
    {
        json assignments = json::array();
        for (const auto &a : r.assignments)
        {
            json plan = json::array();
            for (const auto &e : a.plan)
                plan.push_back(
                    {{"task", taskId(p, e.task)}, {"start", e.start}, {"finish", e.finish}, {"on_time", e.onTime}});
            assignments.push_back(
                {{"robot", robotId(p, a.robot)}, {"expected_utility", a.expectedUtility}, {"tasks", plan}});
        }
        json out = {{"instance", instance},
                    {"solver", r.solver},
                    {"expected_utility", r.expectedUtility},
                    {"runtime_s", r.runtimeSeconds},
                    {"nodes_expanded", r.nodesExpanded},
                    {"low_level_states", r.lowLevelStates},
                    {"certified", r.certified},
                    {"budget_exhausted", r.budgetExhausted},
                    {"gap_bound", r.gapBound},
                    {"upper_bound", r.upperBound},
                    {"note", r.note},
                    {"params", params},
                    {"assignments", assignments}};
        if (!r.policyTrees.empty())
        {
            json trees = json::array();
            for (const auto &t : r.policyTrees)
                trees.push_back(treeJson(p, t));
            out["policy_trees"] = trees;
        }
        return out;
    }

    void printText(std::ostream &out, const AllocationProblem &p, const AllocationResult &r)
    {
        out << std::setprecision(10) << "solver " << r.solver << "  expected utility " << r.expectedUtility
            << "  runtime " << r.runtimeSeconds << " s  nodes " << r.nodesExpanded << "  gap bound " << r.gapBound
            << "  upper bound " << r.upperBound << (r.certified ? "  (certified optimal)" : "") << '\n';
        if (!r.note.empty())
            out << "note: " << r.note << '\n';
        for (const auto &a : r.assignments)
        {
            out << "robot " << robotText(p, a.robot) << " (E[U] " << a.expectedUtility << "):";
            for (const auto &e : a.plan)
                out << "  task " << taskText(p, e.task) << " [" << e.start << ", " << e.finish << "]"
                    << (e.onTime ? "" : " late");
            out << '\n';
        }
    }

    int runAllocate(const std::vector<std::string> &args)
    {
        CLI::App app{"Allocate the tasks of one instance to its robots", "allocate"};
        std::string instance, solver = "scoba", jsonPath;
        bool policyTree = false;
        app.add_option("instance", instance, "instance YAML (docs/allocation.md)")->required();
        app.add_option("--solver", solver,
                       "allocator NAME or NAME:key=value,... (registered: " +
                           fleet::allocation::AllocatorRegistry::instance().knownNames() + ")")
            ->capture_default_str();
        app.add_option("--json", jsonPath, "write the result as JSON to FILE ('-' = standard output)");
        app.add_flag("--policy-tree", policyTree, "include SCoBA's policy trees in the JSON");
        fleet::cli::addRemovedOption(app, "--param", "write solver parameters as --solver NAME:key=value,key=value");
        const int parsed = fleet::cli::parse(app, args);
        if (parsed >= 0)
            return parsed;
        const fleet::cli::OutputFile jsonFile(jsonPath, "--json");  // checked before any work

        const fleet::ComponentSpec spec = fleet::parseComponentSpec(solver, "--solver");
        auto allocator = fleet::allocation::AllocatorRegistry::instance().create(spec, "--solver");
        if (policyTree)
        {
            if (!allocator->params().hasParam("policy_tree"))
                throw fleet::InputError("--policy-tree", spec.name +
                                                             " builds no policy trees (it has no policy_tree "
                                                             "parameter)");
            fleet::applyParam(allocator->params(), "policy_tree", "1", "--policy-tree", spec.name);
        }
        const auto problem = fleet::allocation::readInstance(instance);
        AllocationResult result = allocator->allocate(problem);
        fleet::allocation::attachGapBound(problem, result);
        if (jsonPath.empty())
        {
            printText(std::cout, problem, result);
            return 0;
        }
        const std::string text = resultJson(problem, result, instance, paramsJson(allocator->params())).dump(2) + "\n";
        jsonFile.write(text);
        return 0;
    }
}  // namespace

FLEET_REGISTER_COMMAND(allocate, "allocate", "allocate one instance's tasks with a registered allocator (--solver)",
                       runAllocate);
