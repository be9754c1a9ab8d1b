#ifndef FLEET_ESTIMATION_RAYCASTER_
#define FLEET_ESTIMATION_RAYCASTER_

#include <cstdint>
#include <vector>

#include "core/Grid.h"
#include "core/Pose.h"

namespace fleet
{
    namespace estimation
    {
        /** \brief What one ray found. Obstacles are the closed unit squares of the occupied cells plus
            everything outside the grid; the range is the distance from the origin to the first point of the
            ray that lies in one of them (paper §III-G, d_k). */
        struct RayHit
        {
            /** \brief Distance to the first obstacle point, or the max range when nothing lies within it. */
            double range{0.0};
            /** \brief An obstacle (or the map edge) lies within the max range. */
            bool hit{false};
            /** \brief The first contact is a cell corner (the ray passes exactly through a lattice point or
                runs along a grid line), so the face, and with it the range Jacobian, is ambiguous. */
            bool corner{false};
            /** \brief The origin lies in an obstacle (or on its boundary, or off the map): range 0. */
            bool inside{false};
            /** \brief Outward normal of the face hit, pointing back towards the origin (one of (+-1, 0),
                (0, +-1)); zero when nothing was hit or the origin is inside. */
            int normalX{0};
            int normalY{0};
            /** \brief The occupied cell hit (may lie outside the grid: the map edge). */
            int cellX{0};
            int cellY{0};
        };

        /** \brief Unit direction vectors of K beams spread over 360 degrees, phi_k = 2 pi k / K relative to
            the heading (paper §III-G). Built once so a scan costs one sin/cos, not K. */
        class BeamPattern
        {
        public:
            explicit BeamPattern(int beams);
            int size() const
            {
                return static_cast<int>(cos_.size());
            }
            /** \brief phi_k, the angle of beam \e k relative to the heading. */
            double angle(int k) const;
            double cosine(int k) const
            {
                return cos_[static_cast<std::size_t>(k)];
            }
            double sine(int k) const
            {
                return sin_[static_cast<std::size_t>(k)];
            }

        private:
            std::vector<double> cos_;
            std::vector<double> sin_;
        };

        /** \brief Exact grid ray casting by the Amanatides-Woo traversal ("A Fast Voxel Traversal Algorithm",
            1987): the ray steps from cell to cell through the face it crosses first, so it visits every cell
            it touches and the hit distance is the exact sub-cell parameter where it reaches the first
            occupied cell's face. The grid is copied once into a buffer with a ring of occupied cells around
            it, which makes the map edge an obstacle without a bounds test in the loop; a cast allocates
            nothing and makes no virtual call. */
        class RayCaster
        {
        public:
            RayCaster(const OccupancyGrid &grid, double maxRange);

            double maxRange() const
            {
                return maxRange_;
            }
            int width() const
            {
                return width_;
            }
            int height() const
            {
                return height_;
            }
            /** \brief Blocked test with the edge as obstacle (cells outside the grid are blocked). */
            bool blocked(int x, int y) const
            {
                if (x < -1 || y < -1 || x > width_ || y > height_)
                    return true;
                return cells_[static_cast<std::size_t>((y + 1) * stride_ + (x + 1))] != 0;
            }

            /** \brief Casts from (\e x, \e y) along the unit vector (\e dx, \e dy). */
            RayHit cast(double x, double y, double dx, double dy) const;
            /** \brief Casts along the absolute angle \e angle. */
            RayHit castAngle(double x, double y, double angle) const;
            /** \brief Casts the beams of \e pattern from \e pose (beam k at pose.theta + phi_k) into \e out,
                which must hold pattern.size() entries. */
            void scan(const Pose &pose, const BeamPattern &pattern, RayHit *out) const;
            /** \brief Beam \e k of \e pattern alone, with exactly the direction scan() gives it. */
            RayHit castBeam(const Pose &pose, const BeamPattern &pattern, int k) const;
            /** \brief Direction of beam \e k from heading (cos, sin) = (\e c, \e s): the beam's fixed
                direction rotated by the heading. */
            static void beamDirection(double c, double s, const BeamPattern &pattern, int k, double &dx, double &dy)
            {
                dx = c * pattern.cosine(k) - s * pattern.sine(k);
                dy = s * pattern.cosine(k) + c * pattern.sine(k);
            }

        private:
            RayHit castAlongGridLine(double x, double y, int sx, int sy, bool horizontal) const;
            bool originBlocked(double x, double y) const;

            int width_{0};
            int height_{0};
            int stride_{0};
            double maxRange_{0.0};
            std::vector<std::uint8_t> cells_;
        };
    }  // namespace estimation
}  // namespace fleet

#endif
