// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// World placement of a morph's components: rigid motions interpolated as screws (Chasles), so that the path of a
// rigid motion does not depend on a pivot point, and components that move together stay together.

#ifndef CGAL_ISOMETRIC_MORPHING_SCREW_MOTION_H
#define CGAL_ISOMETRIC_MORPHING_SCREW_MOTION_H

#include <CGAL/Isometric_morphing/Shape_space.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingRef

The screw motion that interpolates a rigid motion \f$ M: x \mapsto R x + d \f$ from the identity (\f$ t = 0 \f$)
to \f$ M \f$ (\f$ t = 1 \f$): by Chasles' theorem \f$ M \f$ is a rotation by \f$ \theta \in [0, \pi] \f$ about
an axis \f$ u \f$ through some point \f$ p \f$ followed by a translation \f$ s u \f$ along that axis, and
\f$ M(t) \f$ turns by \f$ t \theta \f$ about the same axis and slides by \f$ t s \f$. This is the screw linear
interpolation (ScLERP) of the dual quaternion of \f$ M \f$. It depends on the motion only, not on a pivot: two
bodies under the same rigid motion follow the same interpolated motion, and the path of a point does not depend
on which point is taken as the origin. Values of `t` outside \f$ [0, 1] \f$ continue the screw.

The translation is evaluated in a form without the axis point \f$ p \f$, which is far away for small angles:
the part of \f$ d \f$ orthogonal to \f$ u \f$ becomes
\f$ \frac{\sin(t\theta/2)}{\sin(\theta/2)} \mathrm{Rot}_u\big((t-1)\theta/2\big)\, d_\perp \f$, which tends to
\f$ t\, d_\perp \f$ as \f$ \theta \to 0 \f$ (a pure translation is interpolated linearly). At \f$ \theta = \pi \f$
the axis direction is the one `Eigen::AngleAxisd` picks: a half turn has two screws, both valid.
*/
class Screw_motion_interpolation
{
public:
  /// creates the interpolation of the identity.
  Screw_motion_interpolation() = default;

  /// precomputes the screw of `motion` (a rigid motion: its linear part a rotation).
  explicit Screw_motion_interpolation(const Eigen::Isometry3d& motion) : m_motion(motion)
  {
    const Eigen::AngleAxisd turn(Eigen::Quaterniond(motion.linear()).normalized());
    m_angle = turn.angle();
    m_axis = turn.axis();
    const Eigen::Vector3d d = motion.translation();
    m_slide = m_axis.dot(d);
    m_orthogonal = d - m_slide * m_axis;
  }

  /// returns the interpolated motion at time `t`; exactly the identity at 0 and the given motion at 1.
  Eigen::Isometry3d at(double t) const
  {
    if(t == 1.0) return m_motion;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if(t == 0.0) return motion;
    motion.linear() = Eigen::AngleAxisd(t * m_angle, m_axis).toRotationMatrix();
    const double ratio = m_angle == 0.0 ? t : std::sin(0.5 * t * m_angle) / std::sin(0.5 * m_angle);
    const double phase = 0.5 * (t - 1.0) * m_angle;
    motion.translation() = t * m_slide * m_axis +
                           ratio * (std::cos(phase) * m_orthogonal + std::sin(phase) * m_axis.cross(m_orthogonal));
    return motion;
  }

  /// returns the rotation angle \f$ \theta \in [0, \pi] \f$ of the whole motion.
  double angle() const { return m_angle; }

private:
  Eigen::Isometry3d m_motion = Eigen::Isometry3d::Identity();
  Eigen::Vector3d m_axis = Eigen::Vector3d::UnitZ(), m_orthogonal = Eigen::Vector3d::Zero();
  double m_angle = 0, m_slide = 0;
};

/*!
\ingroup PkgIsometricMorphingRef

The world placement of every connected component of a morph at time `t`. Each component \f$ i \f$ has a
placement in the source, \f$ X_i(0) \f$, and in the target, \f$ X_i(1) \f$ (for the morph: its canonical
frames; for a baseline: the identity and its best rigid fit), so it moves by \f$ S_i = X_i(1) X_i(0)^{-1} \f$.
All components share one common reference motion \f$ G \f$ (the best rigid fit of the whole mesh, see
`best_rigid_fit()`), and each moves by
\f[ X_i(t) = G(t)\, D_i(t)\, X_i(0), \qquad D_i = G^{-1} S_i, \f]
with \f$ G(t) \f$ and \f$ D_i(t) \f$ screw interpolations (`Screw_motion_interpolation`). Components that move
by the same rigid motion as the whole (\f$ S_i = G \f$) move by exactly \f$ G(t) \f$, and so stay together along
the whole path; components whose motions differ by a little move apart by a little (\f$ D_i \f$ is close to the
identity). The path does not depend on pivot points, so a rigid pair morphs along the same path whatever its
root faces. \f$ X_i(0) \f$ and \f$ X_i(1) \f$ are reproduced exactly.
*/
class Component_placement_interpolation
{
public:
  /// creates the placement of no component.
  Component_placement_interpolation() = default;

  /*!
  precomputes the placements: `source[i]` and `target[i]` place component `i` in the source and the target,
  `common` is the reference motion \f$ G \f$.
  */
  Component_placement_interpolation(const std::vector<Eigen::Isometry3d>& source,
                                    const std::vector<Eigen::Isometry3d>& target, const Eigen::Isometry3d& common)
    : m_source(source), m_target(target), m_common(common)
  {
    const Eigen::Isometry3d common_inverse = common.inverse(Eigen::Isometry);
    for(std::size_t i = 0; i < source.size(); ++i)
      m_relative.emplace_back(common_inverse * target[i] * source[i].inverse(Eigen::Isometry));
  }

  /// returns the number of components.
  std::size_t size() const { return m_source.size(); }

  /// returns the placement of component `i` at time `t`.
  Eigen::Isometry3d at(std::size_t i, double t) const
  {
    if(t == 0.0) return m_source[i];
    if(t == 1.0) return m_target[i];
    return m_common.at(t) * m_relative[i].at(t) * m_source[i];
  }

  /// returns the placements of all components at time `t` (the common motion evaluated once).
  std::vector<Eigen::Isometry3d> at(double t) const
  {
    std::vector<Eigen::Isometry3d> placements;
    placements.reserve(size());
    if(t == 0.0 || t == 1.0) {
      for(std::size_t i = 0; i < size(); ++i) placements.push_back(at(i, t));
      return placements;
    }
    const Eigen::Isometry3d common = m_common.at(t);
    for(std::size_t i = 0; i < size(); ++i) placements.push_back(common * m_relative[i].at(t) * m_source[i]);
    return placements;
  }

private:
  std::vector<Eigen::Isometry3d> m_source, m_target;
  Screw_motion_interpolation m_common;
  std::vector<Screw_motion_interpolation> m_relative;
};

/*!
\ingroup PkgIsometricMorphingRef

returns the rigid motion that best carries the points `from` onto the points `to` (the same number of points,
at least one), in the least-squares sense (Kabsch; Eigen's `umeyama()` without scaling). With fewer than three
points in general position the rotation is one of the optimal ones.
*/
inline Eigen::Isometry3d best_rigid_fit(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to)
{
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for(std::size_t i = 0; i < from.size(); ++i) {
    a.col(Eigen::Index(i)) = from[i];
    b.col(Eigen::Index(i)) = to[i];
  }
  Eigen::Isometry3d motion;
  motion.matrix() = Eigen::umeyama(a, b, false);
  return motion;
}

/// returns the placement of canonical coordinates in the world that `frame` describes (canonical to world).
inline Eigen::Isometry3d placement_of(const Canonical_frame& frame)
{
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  placement.linear() = frame.rotation.transpose();
  placement.translation() = frame.origin;
  return placement;
}

/// returns the canonical frame of a placement (the inverse of `placement_of()`).
inline Canonical_frame frame_of(const Eigen::Isometry3d& placement)
{
  Canonical_frame frame;
  frame.rotation = placement.linear().transpose();
  frame.origin = placement.translation();
  return frame;
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_SCREW_MOTION_H
