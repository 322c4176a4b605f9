// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_FIT_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_FIT_H

#include <CGAL/Isometric_morphing/Reconstruction_method.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Anderson_acceleration.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Least_squares_fit.h>
#include <CGAL/Isometric_morphing/internal/reconstruction/Reconstruction_interface.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Reconstruction_method::refined (documented there): the least-squares fit of the face copies where they fit
// together exactly; elsewhere the fit of per-face targets turned by each face's own interpolated rotation, then
// local/global iterations on E = sum_f sum_ij |x_j - x_i - R_f e_ij|^2, sped up by Anderson acceleration.
class Refined_fit : public Reconstruction_defaults
{
  typedef Eigen::Vector3d Vector3;

public:
  static constexpr Reconstruction_method method = Reconstruction_method::refined;

  explicit Refined_fit(const Reconstruction_input& input)
    : m_fit(input.walk), m_iterations(input.refinement_iterations), m_tolerance(input.refinement_tolerance)
  {
    m_exact = m_fit.face_copies_fit_exactly(input.walk);
    if(!m_exact) build_face_rotations(input);
  }

  bool uses_exact_walk() const { return m_exact; }
  std::size_t number_of_factorizations() const { return m_fit.edge_fit().number_of_factorizations(); }
  // The factored fit of the faces' edge vectors (the least-squares method's, shared by the Gauss-Newton method).
  const Face_copy_fit& face_copy_fit() const { return m_fit; }

  void positions(const Tree_walk& walk, const World_placement& placement, double t, std::vector<Vector3>& p) const
  {
    thread_local std::vector<Vector3> targets;
    p.assign(p.size(), Vector3::Zero());
    if(m_exact) {
      m_fit.fit_copies(walk, t, targets, p);
      return;
    }
    rotated_face_targets(walk, placement, t, targets);
    for(const Root_placement& r : walk.roots) p[r.a] = Vector3::Zero();  // the pinned vertices
    m_fit.edge_fit().fit(targets, p);
    refine(walk, t, targets, p);
  }

private:
  // A face's rotation from source to target and its source plane's frame (u, v), in the world.
  struct Face_turn
  {
    Vector3 axis;
    double angle;  // in [0, pi]
    Vector3 u, v;
  };

  // The edges j -> j+1 of a face in 2D, in the frame (u, v) of its source plane: in the source, and in the
  // target turned back by the face's rotation. The local step reads these only: they are kept apart, small.
  struct Face_shape
  {
    Eigen::Vector2d source[3], target[3];
    Eigen::Vector2d at(std::size_t j, double t) const { return (1 - t) * source[j] + t * target[j]; }
  };

  // The local/global iterations x <- G(x), accelerated. An accelerated x whose energy is higher than the last
  // one is replaced by the plain G(x), and the history restarts: the energy never increases.
  void refine(const Tree_walk& walk, double t, std::vector<Vector3>& targets, std::vector<Vector3>& p) const
  {
    const Eigen::Index size = Eigen::Index(3 * p.size());
    auto flat = [size](std::vector<Vector3>& v) { return Eigen::Map<Eigen::VectorXd>(v[0].data(), size); };
    thread_local std::vector<Vector3> plain;  // G(x)
    thread_local Anderson_acceleration anderson;
    anderson.start(size);
    bool accelerated = false;
    double previous_energy = std::numeric_limits<double>::infinity();
    for(std::size_t iteration = 0; iteration < m_iterations; ++iteration) {
      double energy = local_step(walk, t, p, targets);
      if(accelerated && energy > previous_energy) {
        p = plain;
        anderson.restart();
        energy = local_step(walk, t, p, targets);
      }
      if(iteration > 0 && previous_energy - energy <= m_tolerance * previous_energy)
        break;
      previous_energy = energy;

      // No acceleration now or later (the last iterations): the plain step, in place.
      const std::size_t left = m_iterations - iteration - 1;
      if(left == 0 || (left == 1 && !anderson.has_previous())) {
        m_fit.edge_fit().fit(targets, p);
        accelerated = false;
        continue;
      }
      plain = p;
      m_fit.edge_fit().fit(targets, plain);
      const Eigen::VectorXd image = flat(plain), residual = image - flat(p);
      if(residual.norm() <= 1e-14 * (image.norm() + 1e-300)) {
        p = plain;
        break;
      }
      // The last iteration takes the plain G(x): an accelerated x would go out unchecked.
      accelerated = anderson.record(image, residual) && iteration + 1 < m_iterations;
      if(accelerated)
        flat(p) = anderson.accelerated(image, residual);
      else
        p = plain;
    }
  }

  // The local step at positions p: turns each face's rest triangle at time t (its edges in 2D, in a frame of
  // its plane) to the rotation that fits the current triangle best, writes the turned edges into `targets` and
  // returns the energy E for them. The best rotation of a triangle's edges onto another's takes normal onto
  // normal and then turns about it by the 2D Procrustes angle: in the frames (u, v) of the two planes, a closed
  // form without trigonometry or SVD.
  double local_step(const Tree_walk& walk, double t, const std::vector<Vector3>& p, std::vector<Vector3>& targets) const
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    double energy = 0;
    for(std::size_t slot = 0; slot < targets.size(); slot += 3) {
      const Face_shape& shape = m_face_shapes[slot / 3];
      Eigen::Vector2d rest[3];
      for(std::size_t j = 0; j < 3; ++j) rest[j] = shape.at(j, t);
      Vector3 current[3];
      for(std::size_t j = 0; j < 3; ++j) current[j] = p[corners[slot + (j + 1) % 3]] - p[corners[slot + j]];
      const Vector3 normal = current[0].cross(current[1]);
      const double normal_norm = normal.norm(), u_norm = current[0].norm();
      if(normal_norm > 0 && u_norm > 0) {  // else a degenerate current face keeps its last targets
        // Reciprocals: divisions cost here as much as all the rest of the step.
        const Vector3 u = current[0] * (1 / u_norm), v = normal.cross(u) * (1 / normal_norm);
        double cosine = 0, sine = 0;
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          const double bu = current[j].dot(u), bv = current[j].dot(v);
          cosine += a.x() * bu + a.y() * bv;
          sine += a.x() * bv - a.y() * bu;
        }
        const double h = std::sqrt(cosine * cosine + sine * sine);
        if(h > 0) {
          const double inverse = 1 / h;
          cosine *= inverse;
          sine *= inverse;
        } else {
          cosine = 1;
        }
        for(std::size_t j = 0; j < 3; ++j) {
          const Eigen::Vector2d& a = rest[j];
          targets[slot + j] = (cosine * a.x() - sine * a.y()) * u + (sine * a.x() + cosine * a.y()) * v;
        }
      }
      for(std::size_t j = 0; j < 3; ++j) energy += (current[j] - targets[slot + j]).squaredNorm();
    }
    return energy;
  }

  // The per-face data, in the order of faces(mesh): the face's rotation from source to target in the world
  // (its normal onto the target normal, then the best turn about it), as an axis and an angle, and its edges
  // in the source and in the target turned back.
  void build_face_rotations(const Reconstruction_input& input)
  {
    const std::vector<std::uint32_t>& corners = input.walk.face_vertices;
    m_face_turns.resize(corners.size() / 3);
    m_face_shapes.resize(m_face_turns.size());
    for(std::size_t face = 0; face < m_face_turns.size(); ++face) {
      const std::uint32_t* corner = &corners[3 * face];
      Vector3 s[3], g[3];  // world coordinates about the centroids
      for(std::size_t j = 0; j < 3; ++j) {
        s[j] = input.source_positions[corner[j]];
        g[j] = input.target_positions[corner[j]];
      }
      const Vector3 source_centroid = (s[0] + s[1] + s[2]) / 3, target_centroid = (g[0] + g[1] + g[2]) / 3;
      for(std::size_t j = 0; j < 3; ++j) {
        s[j] -= source_centroid;
        g[j] -= target_centroid;
      }
      const Vector3 target_normal = g[0].cross(g[1]).normalized();
      const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(s[0].cross(s[1]), target_normal);
      double cosine = 0, sine = 0;  // of the best turn about the target normal (2D Procrustes)
      for(std::size_t j = 0; j < 3; ++j) {
        const Vector3 tilted = tilt * s[j];
        cosine += tilted.dot(g[j]);
        sine += target_normal.dot(tilted.cross(g[j]));
      }
      const Eigen::Quaterniond rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(sine, cosine), target_normal)) * tilt;

      Face_turn& turn = m_face_turns[face];
      const Eigen::AngleAxisd axis_angle(rotation);
      turn.axis = axis_angle.axis();
      turn.angle = axis_angle.angle();
      const Vector3 u = (s[1] - s[0]).normalized(), v = s[0].cross(s[1]).normalized().cross(u);
      turn.u = u;
      turn.v = v;
      const Eigen::Quaterniond back = rotation.conjugate();
      Face_shape& shape = m_face_shapes[face];
      for(std::size_t j = 0; j < 3; ++j) {
        const Vector3 source_edge = s[(j + 1) % 3] - s[j], target_edge = back * (g[(j + 1) % 3] - g[j]);
        shape.source[j] = Eigen::Vector2d(source_edge.dot(u), source_edge.dot(v));
        shape.target[j] = Eigen::Vector2d(target_edge.dot(u), target_edge.dot(v));
      }
    }
  }

  // The start where the face copies do not fit together, in the style of a deformation-gradient interpolation:
  // every face on its own, its shape interpolated linearly between its source and (turned back) target shapes,
  // turned by its own rotation interpolated in the world (the angle linearly about a fixed axis, which is
  // slerp), taken to the component's canonical frame at t. Unlike the walk's copies these do not drift along
  // the tree: neighbouring faces turn alike, so their targets agree to first order. Writes the target edge
  // vectors, three per face in the order of faces(mesh).
  void rotated_face_targets(const Tree_walk& walk, const World_placement& placement, double t,
                            std::vector<Vector3>& targets) const
  {
    const std::vector<std::uint32_t>& corners = walk.face_vertices;
    targets.resize(corners.size());
    const std::vector<Canonical_frame> to_canonical = placement.frames_at(t);  // from the world, by component
    for(std::size_t face = 0; face < m_face_turns.size(); ++face) {
      const Face_turn& turn = m_face_turns[face];
      const Eigen::Matrix3d& frame = to_canonical[placement.component_of_vertex(corners[3 * face])].rotation;
      // Rodrigues' formula: x turned by the angle t * angle about the axis.
      const double cosine = std::cos(t * turn.angle), sine = std::sin(t * turn.angle);
      auto turned = [&](const Vector3& x) {
        return Vector3(frame * (cosine * x + sine * turn.axis.cross(x) + (1 - cosine) * turn.axis.dot(x) * turn.axis));
      };
      const Vector3 u = turned(turn.u), v = turned(turn.v);
      for(std::size_t j = 0; j < 3; ++j) {
        const Eigen::Vector2d a = m_face_shapes[face].at(j, t);
        targets[3 * face + j] = a.x() * u + a.y() * v;
      }
    }
  }

  Face_copy_fit m_fit;
  std::size_t m_iterations;
  double m_tolerance;
  bool m_exact = false;                   // the face copies fit together exactly (tested once, at setup)
  std::vector<Face_turn> m_face_turns;    // where they do not, by face
  std::vector<Face_shape> m_face_shapes;  // the same
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_RECONSTRUCTION_REFINED_FIT_H
