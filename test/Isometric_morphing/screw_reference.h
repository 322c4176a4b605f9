// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An independent screw linear interpolation (ScLERP) of a rigid motion through its unit dual quaternion, by the
// screw parameters of Kavan et al. 2008 ("Geometric skinning with approximate dual quaternion blending",
// appendix): the tests' reference for Screw_motion.h, written without it.

#ifndef ISOMETRIC_MORPHING_TEST_SCREW_REFERENCE_H
#define ISOMETRIC_MORPHING_TEST_SCREW_REFERENCE_H

#include <CGAL/number_type_config.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace test {

struct Dual_quaternion
{
  Eigen::Quaterniond real, dual;

  explicit Dual_quaternion(const Eigen::Isometry3d& m)
  {
    real = Eigen::Quaterniond(m.linear()).normalized();
    if(real.w() < 0) real.coeffs() = -real.coeffs();  // the shorter way round
    const Eigen::Quaterniond translation(0, m.translation().x(), m.translation().y(), m.translation().z());
    dual.coeffs() = 0.5 * (translation * real).coeffs();
  }

  // q^t; the rotation angle must not be 0.
  Eigen::Isometry3d power(double t) const
  {
    const double half = std::acos(std::min(1.0, real.w()));  // theta / 2
    const Eigen::Vector3d l = real.vec() / std::sin(half);
    const double s = -2.0 * dual.w() / std::sin(half);
    const Eigen::Vector3d m = (dual.vec() - 0.5 * s * std::cos(half) * l) / std::sin(half);
    const double h = t * half;
    const Eigen::Quaterniond r(std::cos(h), std::sin(h) * l.x(), std::sin(h) * l.y(), std::sin(h) * l.z());
    const Eigen::Vector3d dv = std::sin(h) * m + 0.5 * t * s * std::cos(h) * l;
    const Eigen::Quaterniond d(-0.5 * t * s * std::sin(h), dv.x(), dv.y(), dv.z());
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    result.linear() = r.toRotationMatrix();
    Eigen::Quaterniond translation;
    translation.coeffs() = 2.0 * (d * r.conjugate()).coeffs();
    result.translation() = translation.vec();
    return result;
  }
};

inline Eigen::Isometry3d rigid_motion(double degrees, const Eigen::Vector3d& axis, const Eigen::Vector3d& translation)
{
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(degrees * CGAL_PI / 180.0, axis.normalized()).toRotationMatrix();
  m.translation() = translation;
  return m;
}

} // namespace test

#endif
