/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/lacam/LaCAM.h"

#include "planners/registry/PlannerRegistry.h"

namespace fleet
{
    namespace planners
    {
        LaCAM::LaCAM(const ob::SpaceInformationPtr &si) : JointPlanner(si, "LaCAM")
        {
            specs_.optimizingPaths = true;
            declareParam<bool>("anytime", this, &LaCAM::setAnytime, &LaCAM::getAnytime, "0,1");
            declareParam<bool>("swap", this, &LaCAM::setSwap, &LaCAM::getSwap, "0,1");
            declareParam<bool>("dodge", this, &LaCAM::setDodge, &LaCAM::getDodge, "0,1");
            declareParam<double>("restart", this, &LaCAM::setRestart, &LaCAM::getRestart, "0.:0.001:1.");
            declareParam<int>("guide", this, &LaCAM::setGuide, &LaCAM::getGuide, "0:1:10");
            declareParam<unsigned int>("seed", this, &LaCAM::setSeed, &LaCAM::getSeed, "0:1:4294967295");
            addAnytimeProgressProperties(bestSumOfCosts_, firstSolutionSeconds_, bestSolutionSeconds_);
        }

        void LaCAM::setRestart(double p)
        {
            if (!(p >= 0.0 && p <= 1.0))
                throw ompl::Exception(getName(), "restart must be a probability in [0, 1]");
            restart_ = p;
        }

        void LaCAM::setGuide(int rounds)
        {
            if (rounds < 0 || rounds > 10)
                throw ompl::Exception(getName(), "guide must be in 0 .. 10");
            guide_ = rounds;
        }

        void LaCAM::resetRecords()
        {
            bestSumOfCosts_ = -1;
            firstSolutionSeconds_ = -1.0;
            bestSolutionSeconds_ = -1.0;
            provedOptimal_ = false;
            std::lock_guard<std::mutex> lock(improvementsMutex_);
            improvements_.clear();
        }

        void LaCAM::clear()
        {
            JointPlanner::clear();
            resetRecords();
        }

        ob::PlannerStatus LaCAM::solve(const ob::PlannerTerminationCondition &ptc)
        {
            solveStart_ = std::chrono::steady_clock::now();
            resetRecords();
            return JointPlanner::solve(ptc);
        }

        std::vector<LacamImprovement> LaCAM::improvements() const
        {
            std::lock_guard<std::mutex> lock(improvementsMutex_);
            return improvements_;
        }

        JointSearchResult LaCAM::solveInstance(const MapfInstance &instance, const std::function<bool()> &stop)
        {
            LacamSearch::Options options;
            options.anytime = anytime_;
            options.swap = swap_;
            options.dodge = dodge_;
            options.restartProbability = restart_;
            options.guideRounds = guide_;
            options.seed = seed_;
            options.clockStart = solveStart_;
            LacamSearch search(instance, options,
                               LacamCounters{highLevelExpanded_, lowLevelExpanded_, bestSumOfCosts_,
                                             firstSolutionSeconds_, bestSolutionSeconds_});
            JointSearchResult r = search.run(stop);
            provedOptimal_ = search.provedOptimal();
            std::lock_guard<std::mutex> lock(improvementsMutex_);
            improvements_ = search.improvements();
            return r;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(LaCAM, (fleet::planners::PlannerInfo{
                                  "LaCAM",
                                  "anytime: first plan fast, then better ones (eventually optimal); "
                                  "complete: reports unsolvable when the search space is exhausted",
                                  fleet::planners::PlannerSpace::Joint, true,
                                  [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                  { return std::make_shared<fleet::planners::LaCAM>(si); }}));
