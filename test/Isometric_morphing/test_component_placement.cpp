// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// World placement: a rigid motion is interpolated as a screw, the same for every component and whatever the
// root face, so that parts that move together stay together. Checked against an independent dual-quaternion
// ScLERP (screw_reference.h) on a generated body with two small separate parts.

#define BOOST_TEST_MODULE component_placement
#include <boost/test/unit_test.hpp>

#include "screw_reference.h"
#include "test_support.h"

#include <CGAL/Isometric_morphing.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

using namespace test;

namespace {

typedef IM::Isometric_morph<Surface_mesh> Morph;
typedef IM::Reconstruction_method Method;

// The parts of IM::body_with_two_parts(): four vertices each from here on.
const std::size_t first_part = 15;

Eigen::Vector3d as_vector(const std::array<double, 3>& p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

// Moves the target's vertices [begin, end) by `motion`.
void move_target(IM::Pose_pair& pair, const Eigen::Isometry3d& motion, std::size_t begin, std::size_t end)
{
  for(std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3d q = motion * as_vector(pair.target[i]);
    pair.target[i] = {q.x(), q.y(), q.z()};
  }
}

auto with(Method method)
{
  return IM::parameters::reconstruction_method(method);
}

const std::vector<Method> general_methods = {Method::tree, Method::average, Method::exponential,
                                             Method::least_squares, Method::refined, Method::automatic};

// The frame at `t` of `morph` (a morph or a baseline), vertex by vertex in the order of `vertices(mesh)`.
template <class AnyMorph>
std::vector<Eigen::Vector3d> frame_at(const AnyMorph& morph, const Surface_mesh& mesh, double t)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), mesh);
  morph.pose_at(t, frame);
  std::vector<Eigen::Vector3d> points;
  for(Vertex v : vertices(mesh)) points.push_back(vec(get(frame, v)));
  return points;
}

// Largest distance of the frame at `t` from the source moved by the screw interpolation of `motion`.
template <class AnyMorph>
double distance_from_screw_path(const AnyMorph& morph, const Pose_mesh& pm, const Eigen::Isometry3d& motion, double t)
{
  const Eigen::Isometry3d screw = Dual_quaternion(motion).power(t);
  const std::vector<Eigen::Vector3d> frame = frame_at(morph, pm.mesh, t);
  double d = 0;
  std::size_t i = 0;
  for(Vertex v : vertices(pm.mesh)) d = std::max(d, (frame[i++] - screw * vec(pm.mesh.point(v))).norm());
  return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(rigid_turns_of_several_components_follow_one_screw)
{
  for(double degrees : {30.0, 120.0, 179.0}) {
    IM::Pose_pair pair = IM::body_with_two_parts(0.4, 0.4);
    const Eigen::Isometry3d motion = rigid_motion(degrees, Eigen::Vector3d(0.3, 1, -0.5), Eigen::Vector3d(2, -1, 0.5));
    move_target(pair, motion, 0, pair.target.size());
    const Pose_mesh pm(pair);
    const double diagonal = bounding_box_diagonal(pm.mesh, pm.mesh.points());
    for(double t : {0.25, 0.5, 0.75}) {
      for(Method method : general_methods) {
        const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
        BOOST_REQUIRE_EQUAL(morph.number_of_components(), 3u);
        BOOST_TEST(distance_from_screw_path(morph, pm, motion, t) <= 1e-9 * diagonal,
                   degrees << " degrees, " << method << " at t = " << t);
        morph.pose_at(t, pm.frame);
        BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.frame) <= 1e-9 * diagonal);
      }
      const IM::Deformation_gradient_interpolation<Surface_mesh> gradient(pm.mesh, pm.mesh.points(), pm.target);
      BOOST_TEST(distance_from_screw_path(gradient, pm, motion, t) <= 1e-9 * diagonal,
                 degrees << " degrees, deformation gradient at t = " << t);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_rigid_pair_morphs_along_the_same_path_whatever_the_root_face)
{
  IM::Pose_pair pair = IM::folded_plate(4, 2, {2}, {0.4}, {0.4});
  const Eigen::Isometry3d motion = rigid_motion(120, Eigen::Vector3d(1, 0.2, 0.4), Eigen::Vector3d(-1, 3, 2));
  move_target(pair, motion, 0, pair.target.size());
  const Pose_mesh pm(pair);
  for(Method method : {Method::tree, Method::average, Method::least_squares, Method::refined}) {
    const std::vector<Eigen::Vector3d> reference = frame_at(Morph(pm.mesh, pm.mesh.points(), pm.target, with(method)),
                                                            pm.mesh, 0.5);
    for(auto f : faces(pm.mesh)) {
      const std::vector<Eigen::Vector3d> frame = frame_at(Morph(pm.mesh, pm.mesh.points(), pm.target,
                                                                with(method).root_face(f)),
                                                          pm.mesh, 0.5);
      double d = 0;
      for(std::size_t i = 0; i < frame.size(); ++i) d = std::max(d, (frame[i] - reference[i]).norm());
      BOOST_TEST(d <= 1e-12, method << " with root face " << f);
    }
  }
}

BOOST_AUTO_TEST_CASE(parts_that_move_nearly_together_stay_nearly_together)
{
  // The body turns by `motion` and folds (not rigid) or not; part A turns with it, part B by 5 degrees more.
  // Each part i moves rigidly by S_i, the body (the largest component, the common reference) by G, from its
  // canonical frame in the source to that in the target, and the morph moves part i by G(t) D_i(t) with
  // D_i = G^-1 S_i. Distances are invariant under G(t), and a screw moves a point at t in [0, 1] by no more than
  // at t = 1 (chord 2 r sin(t theta / 2) with theta <= pi, slide t s), so for a in A and b in B:
  //   | |a(t) - b(t)| - |a(0) - b(0)| | <= |S_A a - G a| + |S_B b - G b|.
  for(double target_fold : {0.4, 0.6}) {
    // The axis across the line between the parts: turned about their own pivots, they would come closer by
    // about a quarter of their distance at t = 1/2.
    IM::Pose_pair pair = IM::body_with_two_parts(0.4, target_fold);
    const Eigen::Isometry3d motion = rigid_motion(120, Eigen::Vector3d(0.1, 0.2, 1), Eigen::Vector3d(2, -1, 0.5));
    const Eigen::Isometry3d other = rigid_motion(5, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0.1, 0)) * motion;
    move_target(pair, motion, 0, first_part + 4);
    move_target(pair, other, first_part + 4, first_part + 8);
    const Pose_mesh pm(pair);

    for(Method method : general_methods) {
      const Morph morph(pm.mesh, pm.mesh.points(), pm.target, with(method));
      // The body's motion G, from its canonical frames: the component whose root is one of its 16 faces.
      std::size_t body = 0;
      while(std::size_t(morph.root_face(body)) >= 16) ++body;
      auto placement = [](const IM::internal::Canonical_frame& frame) {
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        x.linear() = frame.rotation.transpose();
        x.translation() = frame.origin;
        return x;
      };
      const Eigen::Isometry3d common = placement(morph.target_point().canonical_frame(body)) *
                                       placement(morph.source_point().canonical_frame(body)).inverse();
      auto departure = [&](const Eigen::Isometry3d& own, std::size_t i) {
        return (own * as_vector(pair.source[i]) - common * as_vector(pair.source[i])).norm();
      };
      for(double t : {0.25, 0.5, 0.75}) {
        const std::vector<Eigen::Vector3d> frame = frame_at(morph, pm.mesh, t);
        double worst = -1;  // the largest excess of a change of distance over its bound
        for(std::size_t a = first_part; a < first_part + 4; ++a)
          for(std::size_t b = first_part + 4; b < first_part + 8; ++b) {
            const double change = std::abs((frame[a] - frame[b]).norm() -
                                           (as_vector(pair.source[a]) - as_vector(pair.source[b])).norm());
            worst = std::max(worst, change - departure(motion, a) - departure(other, b));
          }
        BOOST_TEST(worst <= 1e-12, method << " at t = " << t << ", fold " << target_fold << ": excess " << worst);
      }
    }
  }
}
