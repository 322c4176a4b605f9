// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H
#define CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H

#include <CGAL/Isometric_morphing/Shape_space.h>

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
    } else if(M_PI - m_angle < nearly_antipodal_angle) {
      m_mode = Mode::antipodal;
      m_u = quarter_turn(n0, hinge);
      m_second = (n1 - m_u.dot(n1) * m_u).normalized();
      m_first_angle = 0.5 * M_PI;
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

The rigid motion that carries canonical coordinates back to world coordinates at time `t`: its rotation is the
quaternion slerp between the source's and the target's canonical-to-world rotations (the shorter way), its
translation the linear interpolation of the root vertex's positions. At `t = 0` it is the source's canonical
frame, at `t = 1` the target's.
*/
class Rigid_motion_interpolation
{
public:
  /// creates the identity motion.
  Rigid_motion_interpolation() = default;

  /// precomputes the motion between the frames of the source and target poses.
  Rigid_motion_interpolation(const Canonical_frame& source, const Canonical_frame& target)
    : m_q0(Eigen::Matrix3d(source.rotation.transpose())), m_q1(Eigen::Matrix3d(target.rotation.transpose())),
      m_origin0(source.origin), m_origin1(target.origin)
  {}

  /// returns the world-to-canonical frame at time `t`.
  Canonical_frame at(double t) const
  {
    Canonical_frame frame;
    frame.rotation = m_q0.slerp(t, m_q1).toRotationMatrix().transpose();
    frame.origin = (1.0 - t) * m_origin0 + t * m_origin1;
    return frame;
  }

private:
  Eigen::Quaterniond m_q0 = Eigen::Quaterniond::Identity(), m_q1 = Eigen::Quaterniond::Identity();
  Eigen::Vector3d m_origin0 = Eigen::Vector3d::Zero(), m_origin1 = Eigen::Vector3d::Zero();
};

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERPOLATION_H
