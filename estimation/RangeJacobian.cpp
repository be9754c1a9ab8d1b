#include "estimation/RangeJacobian.h"

namespace fleet
{
    namespace estimation
    {
        Eigen::RowVector3d analyticRangeJacobian(const RayHit &hit, double dx, double dy)
        {
            const double nd = hit.normalX * dx + hit.normalY * dy;
            const double nPerp = -hit.normalX * dy + hit.normalY * dx;
            return Eigen::RowVector3d(-hit.normalX / nd, -hit.normalY / nd, -hit.range * nPerp / nd);
        }

        double rangeHeadingCurvature(const RayHit &hit, double dx, double dy)
        {
            const double nd = hit.normalX * dx + hit.normalY * dy;
            return hit.range * (2.0 - nd * nd) / (nd * nd);
        }

        Eigen::RowVector3d numericRangeJacobian(const RayCaster &caster, const Pose &pose, const BeamPattern &pattern,
                                                int k, double delta)
        {
            auto range = [&](double ddx, double ddy, double dth) {
                return caster.castBeam({pose.x + ddx, pose.y + ddy, pose.theta + dth}, pattern, k).range;
            };
            const double inv = 1.0 / (2.0 * delta);
            return Eigen::RowVector3d((range(delta, 0, 0) - range(-delta, 0, 0)) * inv,
                                      (range(0, delta, 0) - range(0, -delta, 0)) * inv,
                                      (range(0, 0, delta) - range(0, 0, -delta)) * inv);
        }

        double numericRangeHeadingCurvature(const RayCaster &caster, const Pose &pose, const BeamPattern &pattern,
                                            int k, double delta)
        {
            auto range = [&](double dth) {
                return caster.castBeam({pose.x, pose.y, pose.theta + dth}, pattern, k).range;
            };
            return (range(delta) - 2.0 * range(0.0) + range(-delta)) / (delta * delta);
        }
    }  // namespace estimation
}  // namespace fleet
