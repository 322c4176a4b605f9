// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H
#define CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H

#include <CGAL/Isometric_morphing/Shape_space.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingShapeSpace

returns the length at time `t` of an edge of length `l0` in the source and `l1` in the target: \f$ (1-t) l_0 + t l_1 \f$.
*/
inline double interpolate_length(double l0, double l1, double t) { return (1.0 - t) * l0 + t * l1; }

/*!
\ingroup PkgIsometricMorphingShapeSpace

The spherical linear interpolation (slerp) between two unit directions \f$ n_0 \f$ and \f$ n_1 \f$,
with the constant per pair precomputed so that each evaluation costs one `sin` and one `cos`.

Let \f$ \Theta \f$ be the angle between them.
- If \f$ \sin\Theta < 10^{-9} \f$ and \f$ \Theta < \pi/2 \f$ (nearly equal), the normalized linear interpolation is used;
  it differs from slerp by \f$ O(\Theta^3) \f$.
- If \f$ \pi - \Theta < 10^{-6} \f$ (exactly or nearly antipodal, where the great circle through both is
  ill-defined) the path is fixed by a hinge direction \f$ h \f$: it first turns \f$ n_0 \f$ about the axis
  \f$ h \f$ (made orthogonal to \f$ n_0 \f$) by a quarter turn, to \f$ m = h \times n_0 \f$, then
  slerps from \f$ m \f$ to \f$ n_1 \f$, at constant angular speed over both parts. For exactly antipodal
  directions this is the rotation about \f$ h \f$ by \f$ t\pi \f$. For a face normal, \f$ h \f$ is the direction
  of the face's hinge edge (the edge to its parent in the dual tree) in the source pose.
- Otherwise \f$ n(t) = \cos(t\Theta) n_0 + \sin(t\Theta) u \f$ with \f$ u \f$ the unit component of \f$ n_1 \f$
  orthogonal to \f$ n_0 \f$, which equals the slerp formula of the paper.

Every evaluation returns a unit vector (never a NaN); `at(0)` is \f$ n_0 \f$ and `at(1)` is \f$ n_1 \f$ up to rounding.
*/
class Direction_interpolation
{
public:
  /// the thresholds described above.
  static constexpr double nearly_equal_sine = 1e-9;
  /// the thresholds described above.
  static constexpr double nearly_antipodal_angle = 1e-6;

  /// creates the identity interpolation \f$ +z \to +z \f$.
  Direction_interpolation() = default;

  /// precomputes the interpolation from unit vector `n0` to unit vector `n1`, using `hinge` only in the antipodal case.
  Direction_interpolation(const Eigen::Vector3d& n0, const Eigen::Vector3d& n1, const Eigen::Vector3d& hinge)
    : m_n0(n0)
  {
    const double sine = n0.cross(n1).norm(), cosine = n0.dot(n1);
    m_angle = std::atan2(sine, cosine);
    if(sine < nearly_equal_sine && cosine > 0) {
      m_mode = Mode::nearly_equal;
      m_u = n1;
    } else if(CGAL_PI - m_angle < nearly_antipodal_angle) {
      m_mode = Mode::antipodal;
      m_u = quarter_turn(n0, hinge);
      m_second = (n1 - m_u.dot(n1) * m_u).normalized();
      m_first_angle = 0.5 * CGAL_PI;
      m_angle = m_first_angle + std::atan2(m_u.cross(n1).norm(), m_u.dot(n1));
    } else {
      m_mode = Mode::slerp;
      m_u = (n1 - cosine * n0).normalized();
    }
  }

  /// returns the angle \f$ \Theta \f$ swept by the whole path.
  double angle() const { return m_angle; }

  /// returns whether the path is the great circle \f$ n(t) = \cos(t\Theta) n_0 + \sin(t\Theta) u \f$ (neither
  /// nearly equal nor nearly antipodal directions), and then writes \f$ n_0 \f$ and \f$ u \f$: `at(t)` is then
  /// `std::cos(t * angle()) * n0 + std::sin(t * angle()) * u`, bit for bit.
  bool is_great_circle(Eigen::Vector3d& n0, Eigen::Vector3d& u) const
  {
    if(m_mode != Mode::slerp)
      return false;
    n0 = m_n0;
    u = m_u;
    return true;
  }

  /// returns the interpolated unit direction at time `t` (`t` outside \f$ [0,1] \f$ extrapolates along the same path).
  Eigen::Vector3d at(double t) const
  {
    switch(m_mode) {
    case Mode::nearly_equal:
      return ((1.0 - t) * m_n0 + t * m_u).normalized();
    case Mode::slerp:
      return std::cos(t * m_angle) * m_n0 + std::sin(t * m_angle) * m_u;
    case Mode::antipodal: {
      const double s = t * m_angle;
      if(s <= m_first_angle)
        return std::cos(s) * m_n0 + std::sin(s) * m_u;
      const double r = s - m_first_angle;
      return std::cos(r) * m_u + std::sin(r) * m_second;
    }
    }
    return m_n0;
  }

  /// returns the derivative of `at()` with respect to `t` (a tangent vector at `at(t)`).
  Eigen::Vector3d derivative(double t) const
  {
    switch(m_mode) {
    case Mode::nearly_equal: {
      const Eigen::Vector3d q = (1.0 - t) * m_n0 + t * m_u, dq = m_u - m_n0, p = q.normalized();
      return (dq - p.dot(dq) * p) / q.norm();
    }
    case Mode::slerp:
      return m_angle * (-std::sin(t * m_angle) * m_n0 + std::cos(t * m_angle) * m_u);
    case Mode::antipodal: {
      const double s = t * m_angle;
      if(s <= m_first_angle)
        return m_angle * (-std::sin(s) * m_n0 + std::cos(s) * m_u);
      const double r = s - m_first_angle;
      return m_angle * (-std::sin(r) * m_u + std::cos(r) * m_second);
    }
    }
    return Eigen::Vector3d::Zero();
  }

private:
  enum class Mode { nearly_equal, slerp, antipodal };

  // m = h' x n0 with h' the part of the hinge orthogonal to n0; any orthogonal axis when h is parallel to n0.
  static Eigen::Vector3d quarter_turn(const Eigen::Vector3d& n0, const Eigen::Vector3d& hinge)
  {
    Eigen::Vector3d axis = hinge - hinge.dot(n0) * n0;
    if(axis.norm() < 1e-6 * (hinge.norm() + 1e-300))
      axis = n0.unitOrthogonal();
    return axis.normalized().cross(n0);
  }

  // Slerp: n(t) = cos(t angle) n0 + sin(t angle) u. Nearly equal: u holds n1. Antipodal: u is the
  // quarter-turn direction m, `second` the unit part of n1 orthogonal to m.
  Eigen::Vector3d m_n0 = Eigen::Vector3d::UnitZ(), m_u = Eigen::Vector3d::UnitZ(), m_second = Eigen::Vector3d::UnitX();
  double m_angle = 0, m_first_angle = 0;
  Mode m_mode = Mode::nearly_equal;
};

/*!
\ingroup PkgIsometricMorphingShapeSpace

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

  /// returns the constant velocity \f$ (\omega, v) \f$ of the screw, angular part first: at every time
  /// \f$ M(t)^{-1} \frac{d}{dt} M(t) \f$ maps a point \f$ y \f$ to \f$ \omega \times y + v \f$, with
  /// \f$ \omega = \theta u \f$ and \f$ v \f$ the velocity of the origin at \f$ t = 0 \f$.
  Eigen::Matrix<double, 6, 1> velocity() const
  {
    // d/dt of the translation of at(t) at t = 0.
    const double ratio_rate = m_angle == 0.0 ? 1.0 : 0.5 * m_angle / std::sin(0.5 * m_angle);
    const double phase = -0.5 * m_angle;
    Eigen::Matrix<double, 6, 1> twist;
    twist.head<3>() = m_angle * m_axis;
    twist.tail<3>() = m_slide * m_axis +
                      ratio_rate * (std::cos(phase) * m_orthogonal + std::sin(phase) * m_axis.cross(m_orthogonal));
    return twist;
  }

private:
  Eigen::Isometry3d m_motion = Eigen::Isometry3d::Identity();
  Eigen::Vector3d m_axis = Eigen::Vector3d::UnitZ(), m_orthogonal = Eigen::Vector3d::Zero();
  double m_angle = 0, m_slide = 0;
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H
