#ifndef FLEET_ESTIMATION_RANGEJACOBIAN_
#define FLEET_ESTIMATION_RANGEJACOBIAN_

#include <Eigen/Core>

#include "core/Pose.h"
#include "estimation/RayCaster.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief Jacobian of the expected range h(x, y, theta) of a beam with unit direction d = (\e dx, \e dy)
            that hit the face with outward normal n (paper §III-H, H_lidar): dh/d(x, y) = -n^T / (n.d) and
            dh/dtheta = -h (n.d_perp) / (n.d) with d_perp = (-dy, dx). Valid away from cell corners and for
            n.d != 0; the sensor sits at the robot centre. */
        Eigen::RowVector3d analyticRangeJacobian(const RayHit &hit, double dx, double dy);

        /** \brief Second derivative of that range in the heading: a flat face at distance D seen at angle phi from
            its normal lies at h = D / cos(phi), so d^2h/dtheta^2 = h (1 + sin^2 phi) / cos^2 phi = h (2 - (n.d)^2) /
            (n.d)^2. The range is linear in the position (for a fixed face), so this is its only second-order term; a
            grazing beam's is large, and there the linear model of the EKF update fails. */
        double rangeHeadingCurvature(const RayHit &hit, double dx, double dy);

        /** \brief The same Jacobian by central differences of the cast range with step \e delta, for checking
            the analytic one. */
        Eigen::RowVector3d numericRangeJacobian(const RayCaster &caster, const Pose &pose, const BeamPattern &pattern,
                                                int k, double delta = 1e-4);
        /** \brief The heading curvature by a central second difference with step \e delta, for checking it. */
        double numericRangeHeadingCurvature(const RayCaster &caster, const Pose &pose, const BeamPattern &pattern,
                                            int k, double delta = 1e-3);
    }  // namespace estimation
}  // namespace fleet

#endif
