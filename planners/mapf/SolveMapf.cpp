/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/mapf/SolveMapf.h"

#include <chrono>
#include <map>

#include "core/Error.h"
#include "planners/mapf/JointPlanner.h"
#include "planners/mapf/MapfSetup.h"
#include "planners/mapf/PlanCheck.h"

namespace fleet
{
    namespace planners
    {
        std::string toString(MapfStatus status)
        {
            switch (status)
            {
                case MapfStatus::Solved:
                    return "solved";
                case MapfStatus::Timeout:
                    return "timeout";
                case MapfStatus::Infeasible:
                    return "infeasible";
                case MapfStatus::Failed:
                    break;
            }
            return "failed";
        }

        namespace
        {
            /** The integer progress property \e key of \e progress (solveMapf's copy of the planner's), 0 without
                one. */
            long progressValue(const std::map<std::string, std::string> &progress, const std::string &key)
            {
                const auto it = progress.find(key);
                if (it == progress.end())
                    return 0;
                try
                {
                    return std::stol(it->second);
                }
                catch (const std::exception &)
                {
                    return 0;
                }
            }

            /** The "first solution time REAL" progress property (anytime planners), -1 without one. */
            double firstSolutionSeconds(const std::map<std::string, std::string> &progress)
            {
                const auto it = progress.find("first solution time REAL");
                return it == progress.end() ? -1.0 : std::stod(it->second);
            }

            /** The planner's parameter "window" when it is set (> 0: a windowed plan), else -1. */
            int plannerWindow(const ob::Planner &planner)
            {
                std::string value;
                if (!planner.params().hasParam("window") || !planner.params().getParam("window", value))
                    return -1;
                const int w = std::stoi(value);
                return w > 0 ? w : -1;
            }

            MapfStatus statusOf(const ob::PlannerStatus &status, bool complete)
            {
                switch (ob::PlannerStatus::StatusType(status))
                {
                    case ob::PlannerStatus::EXACT_SOLUTION:
                        return MapfStatus::Solved;
                    case ob::PlannerStatus::TIMEOUT:
                        return MapfStatus::Timeout;
                    case ob::PlannerStatus::INVALID_START:
                    case ob::PlannerStatus::INVALID_GOAL:
                        return MapfStatus::Infeasible;
                    case ob::PlannerStatus::ABORT:
                        return complete ? MapfStatus::Infeasible : MapfStatus::Failed;
                    default:
                        break;
                }
                return MapfStatus::Failed;
            }
        }  // namespace

        void applyPlannerParams(ob::Planner &planner, const std::map<std::string, std::string> &params)
        {
            for (const auto &p : params)
            {
                if (!planner.params().hasParam(p.first))
                {
                    std::vector<std::string> names;
                    planner.params().getParamNames(names);
                    std::string known;
                    for (const auto &n : names)
                        known += (known.empty() ? "" : ", ") + n;
                    throw InputError("--param", "planner " + planner.getName() + " has no parameter '" + p.first +
                                                    "' (has: " + (known.empty() ? "none" : known) + ")");
                }
                bool ok = false;
                try
                {
                    ok = planner.params().setParam(p.first, p.second);
                }
                catch (const std::exception &e)
                {
                    throw InputError("--param " + p.first, "bad value '" + p.second + "': " + e.what());
                }
                if (!ok)
                    throw InputError("--param " + p.first, "bad value '" + p.second + "'");
            }
        }

        MapfResult solveMapf(const std::string &plannerName, const MapfProblem &problem,
                             const std::map<std::string, std::string> &params, double timeLimitSeconds)
        {
            const PlannerInfo info = PlannerRegistry::instance().info(plannerName);
            if (problem.starts.size() != problem.goals.size())
                throw InputError("", "MAPF problem has " + std::to_string(problem.starts.size()) + " starts and " +
                                         std::to_string(problem.goals.size()) + " goals");
            if (info.space != PlannerSpace::Joint && problem.agentCount() != 1)
                throw InputError("--planner", plannerName + " plans a single agent; the instance has " +
                                                  std::to_string(problem.agentCount()) + " agents");
            MapfResult result;
            if (problem.agentCount() == 0)
            {
                result.status = MapfStatus::Solved;
                return result;
            }
            const MapfOmplProblem omplProblem = makeOmplProblem(problem, info.space);
            ob::PlannerPtr planner = info.factory(omplProblem.si);
            applyPlannerParams(*planner, params);
            planner->setProblemDefinition(omplProblem.pdef);
            planner->setup();
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(timeLimitSeconds));
            result.runtimeSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            for (const auto &[name, value] : planner->getPlannerProgressProperties())
                result.progress[name] = value();
            result.highLevelExpanded = progressValue(result.progress, "high level expanded INTEGER");
            result.lowLevelExpanded = progressValue(result.progress, "low level expanded INTEGER");
            result.firstSolutionSeconds = firstSolutionSeconds(result.progress);
            // A planner registered as complete may run in a configuration that is not (JointSearchResult::gaveUp):
            // its ABORT is then a failure, not a proof.
            const auto *joint = dynamic_cast<const JointPlanner *>(planner.get());
            const bool gaveUp = joint != nullptr && joint->gaveUp();
            result.status = statusOf(status, info.complete && !gaveUp);
            if (result.status != MapfStatus::Solved)
            {
                // OMPL 1.5's asString() has no text for ABORT ("Unknown status"): say what it means here.
                const bool abort = ob::PlannerStatus::StatusType(status) == ob::PlannerStatus::ABORT;
                result.message =
                    plannerName + ": " +
                    (!abort                                    ? std::string(status.asString())
                     : result.status == MapfStatus::Infeasible ? std::string("no solution exists")
                                                               : std::string("gave up, which proves nothing"));
                if (joint != nullptr && !joint->failureReason().empty())
                    result.message += " (" + joint->failureReason() + ")";
                return result;
            }
            const auto path = omplProblem.pdef->getSolutionPath();
            const auto *geometric = path ? dynamic_cast<const og::PathGeometric *>(path.get()) : nullptr;
            if (geometric == nullptr)
            {
                result.status = MapfStatus::Failed;
                result.message = plannerName + " reported a solution but added no geometric path";
                return result;
            }
            result.paths = decodePath(*geometric);
            const std::string problemText = checkPlan(problem, result.paths, plannerWindow(*planner));
            if (!problemText.empty())
            {
                result.status = MapfStatus::Failed;
                result.message = plannerName + " returned an invalid plan: " + problemText;
                return result;
            }
            result.sumOfCosts = sumOfCosts(result.paths);
            result.makespan = makespan(result.paths);
            return result;
        }
    }  // namespace planners
}  // namespace fleet
