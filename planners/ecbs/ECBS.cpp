/* fleet: warehouse fleet allocation, planning and simulation. */

#include "planners/ecbs/ECBS.h"

#include "planners/ecbs/EcbsSearch.h"
#include "planners/registry/ParamText.h"
#include "planners/registry/PlannerRegistry.h"

namespace fleet
{
    namespace planners
    {
        ECBS::ECBS(const ob::SpaceInformationPtr &si) : JointPlanner(si, "ECBS")
        {
            declareParam<double>("w", this, &ECBS::setW, &ECBS::getW, "1.:0.01:5.");
            declareParam<bool>("bypass", this, &ECBS::setBypass, &ECBS::getBypass, "0,1");
            declareParam<int>("window", this, &ECBS::setWindow, &ECBS::getWindow, "0:1:1000000");
            declareParam<std::string>("high_level", this, &ECBS::setHighLevel, &ECBS::getHighLevel, "eecbs,focal");
            addPlannerProgressProperty("sum of costs lower bound INTEGER",
                                       [this] { return std::to_string(lowerBound_.load()); });
        }

        void ECBS::setW(double w)
        {
            if (!(w >= 1.0))
                throw ompl::Exception(getName(), "w must be >= 1");
            w_ = w;
        }

        void ECBS::setHighLevel(const std::string &h)
        {
            if (h == "focal")
                highLevel_ = EcbsHighLevel::Focal;
            else if (h == "eecbs")
                highLevel_ = EcbsHighLevel::ExplicitEstimation;
            else
                throw ParamValueError("must be eecbs or focal");
        }

        void ECBS::setWindow(int w)
        {
            if (w < 0)
                throw ompl::Exception(getName(), "window must be >= 0 (0: no window)");
            window_ = w;
        }

        JointSearchResult ECBS::solveInstance(const MapfInstance &instance, const std::function<bool()> &stop)
        {
            EcbsSearch search(instance, w_, bypass_, highLevelExpanded_, lowLevelExpanded_);
            search.setWindow(window_ > 0 ? window_ : -1);
            search.setHighLevel(highLevel_);
            JointSearchResult r = search.run(stop);
            lowerBound_ = search.lowerBound();
            return r;
        }
    }  // namespace planners
}  // namespace fleet

FLEET_REGISTER_PLANNER(ECBS, (fleet::planners::PlannerInfo{
                                 "ECBS",
                                 "sum of costs <= w * optimal (parameter w, default 1.2); complete on "
                                 "solvable instances",
                                 fleet::planners::PlannerSpace::Joint, true,
                                 [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                 { return std::make_shared<fleet::planners::ECBS>(si); }}));
