// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The screw interpolation of rigid motions against an independent dual-quaternion ScLERP, and the placement of
// components relative to a common reference motion.

#define BOOST_TEST_MODULE screw_motion
#include <boost/test/unit_test.hpp>

#include <CGAL/Isometric_morphing/interpolation.h>
#include <CGAL/Isometric_morphing/internal/World_placement.h>

#include "screw_reference.h"

#include <cmath>
#include <random>
#include <vector>

namespace IM = CGAL::Isometric_morphing;

namespace {

using test::Dual_quaternion;
using test::rigid_motion;

double distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
{
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

} // namespace

BOOST_AUTO_TEST_CASE(screw_matches_dual_quaternion_sclerp)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for(double degrees : {0.5, 30.0, 120.0, 179.0}) {
    for(int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d axis(uniform(random), uniform(random), uniform(random));
      const Eigen::Vector3d shift(3 * uniform(random), 3 * uniform(random), 3 * uniform(random));
      const Eigen::Isometry3d m = rigid_motion(degrees, axis, shift);
      const IM::Screw_motion_interpolation screw(m);
      const Dual_quaternion reference(m);
      BOOST_CHECK_CLOSE(screw.angle(), degrees * CGAL_PI / 180.0, 1e-9);
      for(double t : {-0.5, 0.1, 0.25, 0.5, 0.9, 1.7})
        BOOST_CHECK_SMALL(distance(screw.at(t), reference.power(t)), 1e-11);
      BOOST_CHECK_EQUAL(distance(screw.at(0.0), Eigen::Isometry3d::Identity()), 0.0);
      BOOST_CHECK_EQUAL(distance(screw.at(1.0), m), 0.0);
      // A one-parameter group: M(a) M(b) = M(a + b).
      BOOST_CHECK_SMALL(distance(screw.at(0.3) * screw.at(0.45), screw.at(0.75)), 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(screw_of_a_translation_is_linear)
{
  const Eigen::Isometry3d m = rigid_motion(0, Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, -2, 3));
  const IM::Screw_motion_interpolation screw(m);
  for(double t : {0.2, 0.5, 2.0}) {
    BOOST_CHECK_SMALL((screw.at(t).translation() - t * Eigen::Vector3d(1, -2, 3)).norm(), 1e-15);
    BOOST_CHECK_SMALL((screw.at(t).linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  }
  // A tiny angle: no loss of accuracy from the far-away axis point. The half-way motion applied twice is the
  // whole motion (a one-parameter group), to rounding.
  const Eigen::Isometry3d tiny = rigid_motion(1e-9, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0, 0));
  const Eigen::Isometry3d half = IM::Screw_motion_interpolation(tiny).at(0.5);
  BOOST_CHECK_SMALL(distance(half * half, tiny), 1e-15);
}

BOOST_AUTO_TEST_CASE(screw_path_does_not_depend_on_the_pivot)
{
  // The same world motion written about two different origins (conjugated by a change of frame) moves every
  // point along the same path.
  const Eigen::Isometry3d m = rigid_motion(120, Eigen::Vector3d(1, 2, 0.5), Eigen::Vector3d(0.3, -1, 2));
  const Eigen::Isometry3d change = rigid_motion(40, Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(5, 1, -2));
  const IM::Screw_motion_interpolation world(m), local(change.inverse() * m * change);
  const Eigen::Vector3d p(0.7, -0.2, 1.1);
  for(double t : {0.25, 0.5, 0.75})
    BOOST_CHECK_SMALL((world.at(t) * p - change * (local.at(t) * (change.inverse() * p))).norm(), 1e-12);
}

BOOST_AUTO_TEST_CASE(components_under_one_motion_stay_together)
{
  // Three components placed differently in the source, all moved by the same rigid motion: each follows the
  // common screw exactly, whatever its own placement; a component with a different motion follows its own.
  const Eigen::Isometry3d m = rigid_motion(179, Eigen::Vector3d(0.2, 1, 0.1), Eigen::Vector3d(2, 0, 1));
  std::vector<Eigen::Isometry3d> source = {rigid_motion(10, Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 2, 3)),
                                           rigid_motion(70, Eigen::Vector3d::UnitY(), Eigen::Vector3d(-4, 0, 1)),
                                           rigid_motion(150, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 9, 0))};
  std::vector<Eigen::Isometry3d> target;
  for(const auto& s : source) target.push_back(m * s);
  const Eigen::Isometry3d bent = rigid_motion(20, Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 0.5, 0)) * m;
  source.push_back(rigid_motion(5, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(3, 3, 3)));
  target.push_back(bent * source.back());
  // Reference: the first component.
  const IM::internal::Component_placement_interpolation placements(IM::internal::Key_timeline::uniform(2),
                                                                   {source, target}, 0);
  const IM::Screw_motion_interpolation common(m), own(bent);
  for(double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
    const std::vector<Eigen::Isometry3d> at = placements.at(t);
    for(std::size_t i = 0; i < 3; ++i) BOOST_CHECK_SMALL(distance(at[i], common.at(t) * source[i]), 1e-12);
    // The fourth: common motion, then its own relative screw; its endpoints exact.
    const IM::Screw_motion_interpolation relative(m.inverse() * bent);
    BOOST_CHECK_SMALL(distance(at[3], common.at(t) * relative.at(t) * source[3]), 1e-12);
  }
  BOOST_CHECK_EQUAL(distance(placements.at(1.0)[3], target[3]), 0.0);
  BOOST_CHECK_EQUAL(distance(placements.at(0.0)[3], source[3]), 0.0);
}

BOOST_AUTO_TEST_CASE(best_rigid_fit_recovers_a_motion)
{
  const Eigen::Isometry3d m = rigid_motion(120, Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 2, 3));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<Eigen::Vector3d> from, to;
  for(int i = 0; i < 50; ++i) {
    from.emplace_back(uniform(random), uniform(random), uniform(random));
    to.push_back(m * from.back());
  }
  BOOST_CHECK_SMALL(distance(IM::internal::best_rigid_fit(from, to), m), 1e-12);
}
