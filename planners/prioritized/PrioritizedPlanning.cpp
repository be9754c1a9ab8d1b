/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/prioritized/PrioritizedPlanning.h"

#include <algorithm>
#include <numeric>

#include "core/Random.h"
#include "planners/registry/PlannerRegistry.h"
#include "planners/search/ReservationTable.h"
#include "planners/search/SafeIntervalTable.h"
#include "planners/search/Sipp.h"
#include "planners/search/SpaceTimeSearch.h"

namespace fleet
{
    namespace planners
    {
        PrioritizedPass planInOrder(const MapfInstance &instance, const std::vector<std::size_t> &order, bool sipp,
                                    int window, const std::function<bool()> &stop)
        {
            PrioritizedPass pass;
            pass.paths.resize(instance.agentCount());
            SafeIntervalTable intervals(sipp ? instance.graph->cellCount() : 0, window);
            ReservationTable reservations;
            for (const std::size_t agent : order)
            {
                if (stop && stop())
                {
                    pass.outcome = JointSearchResult::Stopped;
                    return pass;
                }
                SpaceTimeResult r;
                if (sipp)
                {
                    SippQuery query;
                    query.start = instance.starts[agent];
                    query.goal = instance.goals[agent];
                    query.distances = &instance.distanceToGoal[agent];
                    query.reservations = &intervals;
                    r = planners::sipp(*instance.graph, query, stop);
                }
                else
                {
                    SpaceTimeQuery query;
                    query.start = instance.starts[agent];
                    query.goal = instance.goals[agent];
                    query.distances = &instance.distanceToGoal[agent];
                    query.constraints = &reservations.constraints();
                    query.boundByEarliestFinish = true;
                    query.preferFewerMoves = true;
                    r = spaceTimeAStar(*instance.graph, query, stop);
                }
                pass.expanded += r.expanded;
                if (r.stopped)
                {
                    pass.outcome = JointSearchResult::Stopped;
                    return pass;
                }
                if (!r.found)
                {
                    pass.failedAgent = static_cast<int>(agent);
                    pass.outcome = JointSearchResult::Exhausted;
                    return pass;
                }
                if (sipp)
                    intervals.reserve(r.path);
                else
                    reservations.reserve(r.path);
                pass.paths[agent] = std::move(r.path);
            }
            pass.outcome = JointSearchResult::Solved;
            return pass;
        }

        PrioritizedPlanning::PrioritizedPlanning(const ob::SpaceInformationPtr &si)
            : JointPlanner(si, "PrioritizedPlanning")
        {
            declareParam<int>("order", this, &PrioritizedPlanning::setOrder, &PrioritizedPlanning::getOrder, "0:1:2");
            declareParam<bool>("sipp", this, &PrioritizedPlanning::setSipp, &PrioritizedPlanning::getSipp, "0,1");
            declareParam<int>("restarts", this, &PrioritizedPlanning::setRestarts, &PrioritizedPlanning::getRestarts,
                              "0:1:1000000");
            declareParam<unsigned int>("seed", this, &PrioritizedPlanning::setSeed, &PrioritizedPlanning::getSeed,
                                       "0:1:4294967295");
            declareParam<int>("window", this, &PrioritizedPlanning::setWindow, &PrioritizedPlanning::getWindow,
                              "0:1:1000000");
        }

        void PrioritizedPlanning::setOrder(int order)
        {
            if (order < 0 || order > 2)
                throw ompl::Exception(getName(), "order must be 0, 1 or 2");
            order_ = order;
        }

        void PrioritizedPlanning::setSipp(bool v)
        {
            if (!v && window_ > 0)
                throw ompl::Exception(getName(), "window needs sipp=1");
            sipp_ = v;
        }

        void PrioritizedPlanning::setRestarts(int n)
        {
            if (n < 0)
                throw ompl::Exception(getName(), "restarts must be >= 0");
            restarts_ = n;
        }

        void PrioritizedPlanning::setWindow(int w)
        {
            if (w < 0)
                throw ompl::Exception(getName(), "window must be >= 0 (0: no window)");
            if (w > 0 && !sipp_)
                throw ompl::Exception(getName(), "window needs sipp=1");
            window_ = w;
        }

        void PrioritizedPlanning::clear()
        {
            JointPlanner::clear();
            failedAgent_ = -1;
        }

        JointSearchResult PrioritizedPlanning::solveInstance(const MapfInstance &instance,
                                                             const std::function<bool()> &stop)
        {
            failedAgent_ = -1;
            const std::size_t k = instance.agentCount();
            std::vector<std::size_t> order(k);
            std::iota(order.begin(), order.end(), 0);
            auto dist = [&](std::size_t i) { return instance.distance(i, instance.starts[i]); };
            if (order_ == 1)
                std::stable_sort(order.begin(), order.end(),
                                 [&](std::size_t a, std::size_t b) { return dist(a) > dist(b); });
            else if (order_ == 2)
                std::stable_sort(order.begin(), order.end(),
                                 [&](std::size_t a, std::size_t b) { return dist(a) < dist(b); });

            std::mt19937_64 rng(mix64(seed_));
            JointSearchResult result;
            for (int attempt = 0;; ++attempt)
            {
                PrioritizedPass pass = planInOrder(instance, order, sipp_, window_ > 0 ? window_ : -1, stop);
                lowLevelExpanded_ += pass.expanded;
                if (pass.outcome == JointSearchResult::Solved)
                {
                    highLevelExpanded_ += static_cast<long>(k);
                    result.outcome = JointSearchResult::Solved;
                    result.paths = std::move(pass.paths);
                    return result;
                }
                if (pass.outcome == JointSearchResult::Stopped)
                {
                    result.outcome = JointSearchResult::Stopped;
                    return result;
                }
                const auto failed = static_cast<std::size_t>(pass.failedAgent);
                const std::size_t position =
                    static_cast<std::size_t>(std::find(order.begin(), order.end(), failed) - order.begin());
                highLevelExpanded_ += static_cast<long>(position);
                const std::string why = "agent " + std::to_string(failed) + " (priority " + std::to_string(position) +
                                        ") finds no path around the agents before it";
                OMPL_INFORM("%s: %s%s", getName().c_str(), why.c_str(),
                            attempt < restarts_ ? "; trying another order" : "");
                if (attempt >= restarts_)
                {
                    failedAgent_ = pass.failedAgent;
                    result.outcome = JointSearchResult::Exhausted;
                    result.reason =
                        why + ", after " + std::to_string(attempt + 1) + (attempt == 0 ? " order" : " orders");
                    return result;
                }
                // The agent that failed goes first; the others in a random order (Fisher-Yates, seeded).
                order.erase(order.begin() + static_cast<std::ptrdiff_t>(position));
                shuffle(order, rng);
                order.insert(order.begin(), failed);
            }
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(PrioritizedPlanning,
                       (fleet::planners::PlannerInfo{
                           "PrioritizedPlanning",
                           "collision-free by construction; suboptimal and incomplete (ABORT when an agent is blocked)",
                           fleet::planners::PlannerSpace::Joint, false,
                           [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                           { return std::make_shared<fleet::planners::PrioritizedPlanning>(si); }}));
